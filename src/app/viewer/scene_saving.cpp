#include "phonglab/app/viewer/scene_saving.h"

#include "phonglab/core/image/atomic_file.h"
#include "phonglab/core/scene/scene_edit.h"

namespace phonglab::app {
namespace {

std::filesystem::path absolute_of(const std::filesystem::path& path) {
    return std::filesystem::absolute(path).lexically_normal();
}

// Free for the viewer: a file it wrote, or a name with nothing there (not even a dangling link).
bool free_for_us(const std::filesystem::path& path, const std::set<std::filesystem::path>& written) {
    std::error_code error;
    return written.contains(absolute_of(path)) ||
           std::filesystem::symlink_status(path, error).type() == std::filesystem::file_type::not_found;
}

// NAME for NAME-<digits>, so that a scene opened from NAME-2.json goes on as NAME-3.json, not as
// NAME-2-2.json; a stem that would be left empty ("-5") or has no digits after its dash stays whole.
std::string unnumbered_stem(const std::string& stem) {
    std::size_t dash = stem.find_last_of('-');
    if (dash == std::string::npos || dash == 0 || dash + 1 == stem.size()) return stem;
    for (std::size_t i = dash + 1; i < stem.size(); ++i)
        if (stem[i] < '0' || stem[i] > '9') return stem;
    return stem.substr(0, dash);
}

}  // namespace

std::filesystem::path numbered_path(const std::filesystem::path& path, int k) {
    std::filesystem::path numbered = path;
    numbered.replace_filename(unnumbered_stem(path.stem().string()) + "-" + std::to_string(k) +
                              path.extension().string());
    return numbered;
}

std::filesystem::path save_path(const std::filesystem::path& wanted,
                                const std::set<std::filesystem::path>& written) {
    if (free_for_us(wanted, written)) return wanted;
    for (int k = 2;; ++k)
        if (std::filesystem::path numbered = numbered_path(wanted, k); free_for_us(numbered, written))
            return numbered;
}

SceneSaver::SceneSaver(std::filesystem::path file, std::string original)
    : file_(std::move(file)), original_(std::move(original)) {}

std::string SceneSaver::save(const Scene& start, const Scene& now) {
    std::filesystem::path path = save_path(file_, written_);
    write_file_atomically(path, edited_scene_json(original_, start, now));
    written_.insert(absolute_of(path));
    if (path == file_) return "saved scene " + path.string();
    return "saved scene " + path.string() + " (" + file_.string() +
           " was not written by this viewer, so it is left as it was)";
}

}  // namespace phonglab::app
