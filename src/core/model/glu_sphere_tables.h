// gluSphere's sine and cosine tables (SGI/Mesa GLU, libutil/quad.c), in GLfloat as GLU keeps them,
// shared by the filled sphere and the wire marker so both land on exactly GLU's vertices.
#pragma once

#include <vector>

namespace phonglab {

inline constexpr int kGluCacheSize = 240;  // GLU's CACHE_SIZE: slices and stacks are clamped below it

struct GluSphereTables {
    int slices;  // after GLU's clamp to kGluCacheSize − 1
    int stacks;
    // Around the axis, angle 2πi/slices; entry [slices] repeats [0] so the last slice closes exactly.
    // Filled up to max(slices, stacks): GLU's bottom apex normal reads the entry at [stacks].
    std::vector<float> sin_slice, cos_slice;  // GLU's sinCache1a/2a, cosCache1a/2a
    // Down the axis, angle πj/stacks, j = 0 … stacks.
    std::vector<float> sin_stack, cos_stack;  // sinCache2b, cosCache2b (GLU_OUTSIDE)
    std::vector<float> ring_radius,
        ring_z;  // sinCache1b, cosCache1b: radius·sin, radius·cos in double, then rounded
};

// Throws std::invalid_argument for slices < 3, stacks < 2 or radius ≤ 0 (or not finite).
GluSphereTables glu_sphere_tables(double radius, int slices, int stacks);

}  // namespace phonglab
