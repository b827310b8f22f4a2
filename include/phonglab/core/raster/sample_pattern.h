// Where a GL context puts the samples of a multisampled pixel, kept as data so that the CPU reference
// multisamples as the GPU does without a context. Each table entry was read from the context with
// glGetMultisamplefv(GL_SAMPLE_POSITION) (tests/gpu/sample_pattern_test.cpp checks it still is).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

namespace phonglab {

struct SamplePattern {
    std::string renderer;               // the GL_RENDERER it was read from, up to the first space: "llvmpipe"
    int samples = 1;                    // the count asked for and given
    std::vector<glm::dvec2> positions;  // in [0, 1]² from the pixel's lower left corner, y up; sample i first
};

// Every pattern the reference knows, by renderer and count.
const std::vector<SamplePattern>& known_sample_patterns();

// The pattern the reference draws `samples` with: one sample at the pixel centre for 1, else
// llvmpipe's pattern of that count (the reference follows llvmpipe); none where it has no such pattern.
std::optional<SamplePattern> reference_sample_pattern(int samples);

// Empty where a context's reported positions for `samples` are the reference's (within 1/512 pixel);
// else why not, in a sentence: the reference cannot stand for that context's multisampled images.
std::string reference_positions_differ(const std::vector<glm::vec2>& reported, int samples);

// The counts reference_sample_pattern() has a pattern for, ascending: 1, 4.
std::vector<int> reference_sample_counts();

}  // namespace phonglab
