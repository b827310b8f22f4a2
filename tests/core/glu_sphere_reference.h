// The tests' own gluSphere, written from GLU's algorithm (SGI/Mesa GLU, libutil/quad.c) for
// GLU_SMOOTH and GLU_OUTSIDE without texture coordinates, feeding a small recorder of GL immediate
// mode that assembles what GL would: fan and quad-strip triangles, line-strip segments.
// It keeps GLU's shape (GLfloat caches, the same loops) on purpose, so that it can be read against
// quad.c line by line, and it shares nothing with src/core.
#pragma once

#include <array>
#include <cmath>
#include <vector>

#include <glm/vec3.hpp>

namespace glu_reference {

struct GlVertex {
    glm::vec3 position;
    glm::vec3 normal;
};

enum class Primitive { triangle_fan, quad_strip, line_strip };

// glBegin / glNormal3f / glVertex3f / glEnd, with GL's assembly rules: a fan v0 v1 … gives
// (v0, vk, vk+1); a quad strip gives quads (v2k, v2k+1, v2k+3, v2k+2), split here into
// (v2k, v2k+1, v2k+3) and (v2k, v2k+3, v2k+2); a line strip gives (vk, vk+1).
struct ImmediateMode {
    glm::vec3 current_normal{0.0f, 0.0f, 1.0f};  // GL's initial normal
    Primitive primitive = Primitive::triangle_fan;
    std::vector<GlVertex> pending;
    std::vector<std::array<GlVertex, 3>> triangles;
    std::vector<std::array<glm::vec3, 2>> segments;

    void begin(Primitive p) {
        primitive = p;
        pending.clear();
    }
    void normal3f(float x, float y, float z) { current_normal = {x, y, z}; }
    void vertex3f(float x, float y, float z) { pending.push_back({{x, y, z}, current_normal}); }
    void end() {
        const std::size_t n = pending.size();
        if (primitive == Primitive::triangle_fan) {
            for (std::size_t k = 1; k + 1 < n; ++k)
                triangles.push_back({pending[0], pending[k], pending[k + 1]});
        } else if (primitive == Primitive::quad_strip) {
            for (std::size_t k = 0; 2 * k + 3 < n; ++k) {
                triangles.push_back({pending[2 * k], pending[2 * k + 1], pending[2 * k + 3]});
                triangles.push_back({pending[2 * k], pending[2 * k + 3], pending[2 * k + 2]});
            }
        } else {
            for (std::size_t k = 0; k + 1 < n; ++k)
                segments.push_back({pending[k].position, pending[k + 1].position});
        }
        pending.clear();
    }
};

enum class DrawStyle { fill, line };

inline void glu_sphere(ImmediateMode& gl, double radius, int slices, int stacks, DrawStyle style) {
    constexpr int kCacheSize = 240;
    constexpr double PI = 3.14159265358979323846;
    // Zero-filled: GLU leaves the entries past [slices] unset, and its bottom apex reads
    // sinCache2a[stacks]; with stacks ≤ slices, as the tests use, that entry is set.
    float sinCache1a[kCacheSize] = {}, cosCache1a[kCacheSize] = {};
    float sinCache2a[kCacheSize] = {}, cosCache2a[kCacheSize] = {};
    float sinCache1b[kCacheSize] = {}, cosCache1b[kCacheSize] = {};
    float sinCache2b[kCacheSize] = {}, cosCache2b[kCacheSize] = {};

    if (slices >= kCacheSize) slices = kCacheSize - 1;
    if (stacks >= kCacheSize) stacks = kCacheSize - 1;

    for (int i = 0; i < slices; i++) {
        float angle = 2 * PI * i / slices;  // GLfloat angle; gluint.h's SIN is C's double sin
        sinCache1a[i] = std::sin(double(angle));
        cosCache1a[i] = std::cos(double(angle));
        sinCache2a[i] = sinCache1a[i];
        cosCache2a[i] = cosCache1a[i];
    }
    for (int j = 0; j <= stacks; j++) {
        float angle = PI * j / stacks;
        sinCache2b[j] = std::sin(double(angle));  // GLU_OUTSIDE
        cosCache2b[j] = std::cos(double(angle));
        sinCache1b[j] = radius * std::sin(double(angle));
        cosCache1b[j] = radius * std::cos(double(angle));
    }
    sinCache1b[0] = 0;  // make sure it comes to a point
    sinCache1b[stacks] = 0;
    sinCache1a[slices] = sinCache1a[0];
    cosCache1a[slices] = cosCache1a[0];
    sinCache2a[slices] = sinCache2a[0];
    cosCache2a[slices] = cosCache2a[0];

    if (style == DrawStyle::fill) {
        // The +z end: a fan around (0, 0, radius), rim walked backwards for GLU_OUTSIDE.
        float sintemp2 = sinCache1b[1], zHigh = cosCache1b[1];
        float sintemp3 = sinCache2b[1], costemp3 = cosCache2b[1];
        gl.normal3f(sinCache2a[0] * sinCache2b[0], cosCache2a[0] * sinCache2b[0], cosCache2b[0]);
        gl.begin(Primitive::triangle_fan);
        gl.vertex3f(0.0f, 0.0f, static_cast<float>(radius));
        for (int i = slices; i >= 0; i--) {
            gl.normal3f(sinCache2a[i] * sintemp3, cosCache2a[i] * sintemp3, costemp3);
            gl.vertex3f(sintemp2 * sinCache1a[i], sintemp2 * cosCache1a[i], zHigh);
        }
        gl.end();

        // The −z end, rim walked forwards.
        sintemp2 = sinCache1b[stacks - 1];
        zHigh = cosCache1b[stacks - 1];
        sintemp3 = sinCache2b[stacks - 1];
        costemp3 = cosCache2b[stacks - 1];
        gl.normal3f(sinCache2a[stacks] * sinCache2b[stacks], cosCache2a[stacks] * sinCache2b[stacks],
                    cosCache2b[stacks]);
        gl.begin(Primitive::triangle_fan);
        gl.vertex3f(0.0f, 0.0f, static_cast<float>(-radius));
        for (int i = 0; i <= slices; i++) {
            gl.normal3f(sinCache2a[i] * sintemp3, cosCache2a[i] * sintemp3, costemp3);
            gl.vertex3f(sintemp2 * sinCache1a[i], sintemp2 * cosCache1a[i], zHigh);
        }
        gl.end();

        // The bands between, one quad strip each: ring j+1 first, then ring j, slice by slice.
        for (int j = 1; j < stacks - 1; j++) {
            float zLow = cosCache1b[j];
            zHigh = cosCache1b[j + 1];
            float sintemp1 = sinCache1b[j];
            sintemp2 = sinCache1b[j + 1];
            sintemp3 = sinCache2b[j + 1];
            costemp3 = cosCache2b[j + 1];
            float sintemp4 = sinCache2b[j], costemp4 = cosCache2b[j];
            gl.begin(Primitive::quad_strip);
            for (int i = 0; i <= slices; i++) {
                gl.normal3f(sinCache2a[i] * sintemp3, cosCache2a[i] * sintemp3, costemp3);
                gl.vertex3f(sintemp2 * sinCache1a[i], sintemp2 * cosCache1a[i], zHigh);
                gl.normal3f(sinCache2a[i] * sintemp4, cosCache2a[i] * sintemp4, costemp4);
                gl.vertex3f(sintemp1 * sinCache1a[i], sintemp1 * cosCache1a[i], zLow);
            }
            gl.end();
        }
    } else {
        // GLU_LINE: circles of latitude, then meridians from pole to pole.
        for (int j = 1; j < stacks; j++) {
            float sintemp1 = sinCache1b[j], costemp1 = cosCache1b[j];
            gl.begin(Primitive::line_strip);
            for (int i = 0; i <= slices; i++)
                gl.vertex3f(sintemp1 * sinCache1a[i], sintemp1 * cosCache1a[i], costemp1);
            gl.end();
        }
        for (int i = 0; i < slices; i++) {
            float sintemp1 = sinCache1a[i], costemp1 = cosCache1a[i];
            gl.begin(Primitive::line_strip);
            for (int j = 0; j <= stacks; j++)
                gl.vertex3f(sintemp1 * sinCache1b[j], costemp1 * sinCache1b[j], cosCache1b[j]);
            gl.end();
        }
    }
}

}  // namespace glu_reference
