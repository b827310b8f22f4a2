// Timing, written once for `phonglab render --frames`, `phonglab bench`, `phonglab verify` and the
// bench's tables: wall-clock milliseconds, and the median of repeated runs (robust to the odd slow
// frame a shared machine throws in).
#pragma once

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace phonglab::bench {

template <class Run>
double time_ms(Run&& run) {
    auto start = std::chrono::steady_clock::now();
    run();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The median of a non-empty list: the upper middle one for an even count.
inline double median(std::vector<double> values) {
    auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    return *middle;
}

// `runs` ≥ 1 timed runs; their median.
template <class Run>
double median_ms(int runs, Run&& run) {
    std::vector<double> ms;
    for (int k = 0; k < std::max(runs, 1); ++k) ms.push_back(time_ms(run));
    return median(std::move(ms));
}

// A frame's median time after `warmup` untimed frames, over at least `frames` frames and enough to
// fill `min_ms` (at most 2000): a millisecond frame measured 15 times on a shared machine is mostly noise.
template <class Draw>
double frame_median_ms(int warmup, int frames, double min_ms, Draw&& draw) {
    double first = 0.0;
    for (int k = 0; k < warmup; ++k) first = time_ms(draw);
    int count = std::max(frames, static_cast<int>(min_ms / std::max(first, 0.01)));
    return median_ms(std::min(count, 2000), draw);
}

// Each frame's median time, measured in `turns` turns of kTurnFrames, the first of each turn untimed
// (it may upload or rebuild what another left), so that all of them see the same machine load: on a
// shared machine the load drifts between settings measured one after the other. frames[i]() draws
// one frame and returns how long it took.
inline constexpr int kTurnFrames = 5;
inline std::vector<double> medians_in_turns(int turns, const std::vector<std::function<double()>>& frames) {
    std::vector<std::vector<double>> ms(frames.size());
    for (int turn = 0; turn < turns; ++turn)
        for (std::size_t i = 0; i < frames.size(); ++i)
            for (int k = 0; k < kTurnFrames; ++k) {
                double took = frames[i]();
                if (k > 0) ms[i].push_back(took);
            }
    std::vector<double> medians;
    for (std::vector<double>& times : ms) medians.push_back(median(std::move(times)));
    return medians;
}

}  // namespace phonglab::bench
