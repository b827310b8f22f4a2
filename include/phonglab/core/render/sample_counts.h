// The one answer to "is this sample count offered here?", whoever offers the counts: a GL context
// (gl::Renderer::offered_sample_counts), the reference's sample positions (reference_sample_counts)
// or the exact renderer's square ray counts (exact_sample_counts). render, verify, the viewer, the
// page and the GL renderer all ask it here, and say a refusal the same way.
#pragma once

#include <string>
#include <vector>

namespace phonglab {

bool offers_samples(const std::vector<int>& offered, int samples);

// "1, 4": the counts as the refusals list them.
std::string sample_counts_text(const std::vector<int>& offered);

// Empty where `offered` has `samples`; else why not, as render and the viewer both say it:
// "ORIGIN: OFFERS 1, 4 samples per pixel" (origin: "--samples 2", "scene.json: /samples: 8").
std::string samples_refusal(int samples, const std::vector<int>& offered, const std::string& origin,
                            const std::string& offers);

}  // namespace phonglab
