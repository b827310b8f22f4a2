// The bench's samples axis (docs/antialiasing.md): N × shading rate × samples per pixel at 512², each
// GPU image measured against the area-sampled truth and the point-sampled one, and the frontier: for
// each error level the cheapest setting that reaches it.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "phonglab/core/scene/scene.h"
#include "phonglab/headless/headless_renderer.h"

namespace phonglab::bench {

// The rays per pixel of "the area-sampled truth": the smallest K whose image is within a small part
// of the bench's smallest reported error of K = 256's (docs/antialiasing.md, the convergence table).
inline constexpr int kAreaTruthSamples = 64;

struct SamplesStudy {
    std::string text;  // the tables, for stdout and bench.txt
    std::string csv;   // one row per setting, for samples.csv and the frontier plot
};

// `offered`: the sample counts the GPU draws with (1 always; 4 where it multisamples). `quick`: fewer N
// and frames. `progress` is told what is being measured.
SamplesStudy study_samples(HeadlessRenderer& gpu, const Scene& base, const std::vector<int>& offered,
                           bool quick, const std::function<void(const std::string&)>& progress);

}  // namespace phonglab::bench
