// S never destroys: a file the viewer did not write is left as it was, and the scene goes beside it.
#include <fstream>
#include <random>
#include <sstream>

#include "catch_compat.h"

#include "phonglab/app/viewer/scene_saving.h"
#include "phonglab/core/scene/scene_json.h"

namespace phonglab::app {
namespace {

namespace fs = std::filesystem;

// A fresh folder under the system's temporary one, removed at the end of the test.
struct Folder {
    fs::path path;
    Folder() {
        std::random_device seed;
        path = fs::temp_directory_path() / ("phonglab-save-" + std::to_string(seed()));
        fs::create_directories(path);
    }
    ~Folder() {
        std::error_code error;
        fs::remove_all(path, error);
    }
};

std::string read(const fs::path& path) {
    std::ifstream file(path);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
}

void write(const fs::path& path, const std::string& text) {
    std::ofstream(path) << text;
}

const std::string kStudentFile = "{\"lights\": [{\"orbit\": {\"theta_deg\": 60}}]}\n";

}  // namespace

TEST_CASE("numbered names go beside the file with the number before the extension", "[save]") {
    CHECK(numbered_path("dir/scene.json", 2) == fs::path("dir/scene-2.json"));
    CHECK(numbered_path("scene", 3) == fs::path("scene-3"));
}

TEST_CASE("the student's own file is left untouched and the scene saved beside it", "[save]") {
    Folder folder;
    fs::path student = folder.path / "scene.json";
    write(student, kStudentFile);
    Scene start = parse_scene(kStudentFile, "scene.json");
    Scene now = start;
    now.lights[0].orbit.phi_deg = 33.0;

    SceneSaver saver(student, kStudentFile);
    std::string line = saver.save(start, now);
    fs::path beside = folder.path / "scene-2.json";
    CHECK(line == "saved scene " + beside.string() + " (" + student.string() +
                      " was not written by this viewer, so it is left as it was)");
    CHECK(read(student) == kStudentFile);
    CHECK(load_scene(beside) == now);

    SECTION("a second S writes over the viewer's own file, not a third one") {
        now.lights[0].orbit.phi_deg = 44.0;
        saver.save(start, now);
        CHECK(load_scene(beside) == now);
        CHECK_FALSE(fs::exists(folder.path / "scene-3.json"));
        CHECK(read(student) == kStudentFile);
    }
    SECTION("a NAME-2 the viewer did not write is passed over too") {
        SceneSaver other(student, kStudentFile);  // another session, which did not write scene-2.json
        other.save(start, now);
        CHECK(fs::exists(folder.path / "scene-3.json"));
    }
}

TEST_CASE("a numbered name is stripped of its number before the next one is put on", "[save]") {
    CHECK(numbered_path("dir/scene-2.json", 3) == fs::path("dir/scene-3.json"));
    CHECK(numbered_path("dir/scene-12-7.json", 2) == fs::path("dir/scene-12-2.json"));
    CHECK(numbered_path("scene-", 2) == fs::path("scene--2"));  // no digits: nothing to strip
    CHECK(numbered_path("-5.json", 2) == fs::path("-5-2.json"));  // nothing would be left of the stem
}

TEST_CASE("a scene opened from an earlier session's NAME-2 is saved to the next free NAME-K", "[save]") {
    Folder folder;
    write(folder.path / "scene.json", kStudentFile);
    fs::path earlier = folder.path / "scene-2.json";  // what an earlier session saved
    write(earlier, kStudentFile);
    write(folder.path / "scene-3.json", kStudentFile);
    Scene start = parse_scene(kStudentFile, "scene-2.json");
    Scene now = start;
    now.lights[0].orbit.phi_deg = 33.0;

    SceneSaver saver(earlier, kStudentFile);
    fs::path next = folder.path / "scene-4.json";
    CHECK(saver.save(start, now) == "saved scene " + next.string() + " (" + earlier.string() +
                                        " was not written by this viewer, so it is left as it was)");
    CHECK(load_scene(next) == now);
    CHECK(read(earlier) == kStudentFile);
    CHECK_FALSE(fs::exists(folder.path / "scene-2-2.json"));
    now.lights[0].orbit.phi_deg = 44.0;
    saver.save(start, now);
    CHECK(load_scene(next) == now);
    CHECK_FALSE(fs::exists(folder.path / "scene-5.json"));
}

TEST_CASE("a name with nothing there is written and then the viewer's own", "[save]") {
    Folder folder;
    fs::path target = folder.path / "phonglab-scene.json";
    SceneSaver saver(target, "");
    Scene start = default_scene();
    Scene now = start;
    now.overlays.normals = true;
    CHECK(saver.save(start, now) == "saved scene " + target.string());
    now.overlays.normals = false;
    CHECK(saver.save(start, now) == "saved scene " + target.string());
    CHECK(load_scene(target) == now);
}

}  // namespace phonglab::app
