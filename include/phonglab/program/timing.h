// Frame timing shared by `phonglab render --frames` and `phonglab bench`: wall-clock milliseconds, and
// the median of repeated runs (robust to the odd slow frame a shared machine throws in).
#pragma once

#include <algorithm>
#include <chrono>
#include <vector>

namespace phonglab::app {

template <class Run>
double time_ms(Run&& run) {
    auto start = std::chrono::steady_clock::now();
    run();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// `runs` ≥ 1 timed runs; the median (the upper middle one for an even count).
template <class Run>
double median_ms(int runs, Run&& run) {
    std::vector<double> ms;
    for (int k = 0; k < std::max(runs, 1); ++k) ms.push_back(time_ms(run));
    auto middle = ms.begin() + static_cast<std::ptrdiff_t>(ms.size() / 2);
    std::nth_element(ms.begin(), middle, ms.end());
    return *middle;
}

}  // namespace phonglab::app
