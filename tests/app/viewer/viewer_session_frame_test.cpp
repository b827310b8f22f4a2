// The viewer session both hosts run (viewer_session.h), in a headless context with a host that
// keeps what it is handed: P's frame comes from the draw, opaque and of the scene's size; S hands
// over the scene as it started and as it is; Q asks the host to quit; a P that no draw took says so.
#include <iostream>
#include <sstream>

#include "catch_compat.h"

#include "gpu_test_support.h"
#include "phonglab/app/viewer/viewer_session.h"

namespace phonglab {
namespace {

constexpr int kSize = 200;

struct KeptHost : app::ViewerHost {
    std::vector<Image> shots;
    std::vector<Scene> saved;
    int quits = 0;
    std::string save_scene(const Scene& start, const Scene& now) override {
        saved = {start, now};
        return "saved scene here";
    }
    std::vector<std::string> save_screenshot(const Image& frame) override {
        shots.push_back(frame);
        return {"saved screenshot " + std::to_string(shots.size())};
    }
    void quit() override { ++quits; }
};

app::Event key(app::Key k) {
    return app::KeyEvent{k};
}

}  // namespace

TEST_CASE("viewer session: P takes the drawn frame, S hands the scene over, Q quits, through the host",
          "[gpu][session]") {
    HeadlessRenderer& gpu = test::headless();
    gpu.make_current(kSize, kSize);
    KeptHost host;
    app::ViewerSession session(gpu.loader(), host, default_scene(), "the default scene", {kSize, kSize},
                               std::nullopt);
    std::ostringstream console;
    std::streambuf* cout = std::cout.rdbuf(console.rdbuf());
    bool changed = session.apply({key(app::Key::up), key(app::Key::p), key(app::Key::p), key(app::Key::s)});
    CHECK(session.screenshots_due() == 2);
    session.draw({kSize, kSize}, 1.0f, false);
    CHECK(session.screenshots_due() == 0);
    int redraws = 0;
    session.perform({kSize, kSize}, {kSize, kSize}, [&] { ++redraws; });
    session.apply({key(app::Key::p), key(app::Key::q)});
    session.perform({kSize, kSize}, {kSize, kSize}, [&] { ++redraws; });  // no draw between: none taken
    std::cout.rdbuf(cout);
    CHECK(changed);
    REQUIRE(host.shots.size() == 2);
    CHECK(host.shots[0].width == kSize);
    CHECK(host.shots[0].height == kSize);
    bool opaque = true;
    for (std::size_t i = 3; i < host.shots[0].rgba.size(); i += 4) opaque = opaque && host.shots[0].rgba[i] == 255;
    CHECK(opaque);
    REQUIRE(host.saved.size() == 2);
    CHECK(host.saved[0] == default_scene());
    CHECK(host.saved[1] == session.state().scene);
    CHECK(host.saved[1] != host.saved[0]);  // the arrow key's change
    CHECK(host.quits == 1);
    CHECK(redraws == 0);
    const std::string text = console.str();
    CHECK(text.find("saved screenshot 1\nsaved screenshot 2\nsaved scene here\n") != std::string::npos);
    CHECK(text.find("cannot save a screenshot of a minimised window\n") != std::string::npos);
}

}  // namespace phonglab
