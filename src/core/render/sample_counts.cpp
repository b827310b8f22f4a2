#include "phonglab/core/render/sample_counts.h"

#include <algorithm>

namespace phonglab {

bool offers_samples(const std::vector<int>& offered, int samples) {
    return std::find(offered.begin(), offered.end(), samples) != offered.end();
}

std::string sample_counts_text(const std::vector<int>& offered) {
    std::string text;
    for (int count : offered) text += (text.empty() ? "" : ", ") + std::to_string(count);
    return text;
}

std::string samples_refusal(int samples, const std::vector<int>& offered, const std::string& origin,
                            const std::string& offers) {
    if (offers_samples(offered, samples)) return {};
    return origin + ": " + offers + " " + sample_counts_text(offered) + " samples per pixel";
}

}  // namespace phonglab
