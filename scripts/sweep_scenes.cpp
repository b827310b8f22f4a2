// The scenes of `phonglab verify`'s sweep, written out as scene files, so that the same views can be
// rendered by `phonglab render` and their images compared between two builds (scripts/image_hashes.sh).
// Not part of the CMake build: image_hashes.sh compiles it against a build's phonglab_core.
// Usage: sweep_scenes SEED COUNT MAX_SIDE OUTDIR  (writes OUTDIR/case-K-WxH.json, K = 0 … COUNT − 1)
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#if __has_include("phonglab/core/sweep/verification_sweep.h")  // the layout in wings
#include "phonglab/core/scene/scene_json.h"
#include "phonglab/core/sweep/verification_sweep.h"
#else  // the flat layout of 97e3a1c and before
#include "phonglab/core/scene_json.h"
#include "phonglab/core/verification_sweep.h"
#endif

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: sweep_scenes SEED COUNT MAX_SIDE OUTDIR\n");
        return 2;
    }
    const std::uint64_t seed = std::strtoull(argv[1], nullptr, 10);
    const int count = std::atoi(argv[2]), max_side = std::atoi(argv[3]);
    const std::string out = argv[4];
    for (int k = 0; k < count; ++k) {
        phonglab::SweepCase c = phonglab::sweep_case(seed, k, max_side);
        std::string name = out + "/case-" + std::to_string(k) + "-" + std::to_string(c.width) + "x" +
                           std::to_string(c.height) + ".json";
        std::ofstream(name) << phonglab::scene_to_json(c.scene);
    }
    return 0;
}
