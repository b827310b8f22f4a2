// File helpers for the tests: a fresh directory per test, whole-file reads and writes, a way to
// make a write fail even for root (who ignores permissions): a file size limit; and a scene text's error.
#pragma once

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include <csignal>

#include <sys/resource.h>
#include <unistd.h>

#include "phonglab/core/scene/scene_json.h"

namespace phonglab::test {

class TempDir {
public:
    TempDir() {
        static std::atomic<int> count{0};
        path_ = std::filesystem::temp_directory_path() /
                ("phonglab-test-" + std::to_string(::getpid()) + "-" + std::to_string(count++));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }
    std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

    // The names in the directory: what a failed write must not have added to.
    std::set<std::string> names() const {
        std::set<std::string> result;
        for (const auto& entry : std::filesystem::directory_iterator(path_))
            result.insert(entry.path().filename());
        return result;
    }

private:
    std::filesystem::path path_;
};

// parse_scene's message for `json_text` read as "scene.json", or "(no error)".
inline std::string error_of(const std::string& json_text) {
    try {
        parse_scene(json_text, "scene.json");
    } catch (const SceneError& error) {
        return error.what();
    }
    return "(no error)";
}

inline std::string read_bytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

// While alive, writing past `bytes` in any file fails with EFBIG (SIGXFSZ is ignored, not fatal).
class FileSizeLimit {
public:
    explicit FileSizeLimit(rlim_t bytes) {
        ::getrlimit(RLIMIT_FSIZE, &saved_);
        saved_handler_ = std::signal(SIGXFSZ, SIG_IGN);
        rlimit limited = saved_;
        limited.rlim_cur = bytes;
        ::setrlimit(RLIMIT_FSIZE, &limited);
    }
    ~FileSizeLimit() {
        ::setrlimit(RLIMIT_FSIZE, &saved_);
        std::signal(SIGXFSZ, saved_handler_);
    }
    FileSizeLimit(const FileSizeLimit&) = delete;
    FileSizeLimit& operator=(const FileSizeLimit&) = delete;

private:
    rlimit saved_{};
    void (*saved_handler_)(int) = nullptr;
};

}  // namespace phonglab::test
