// Line overlays as GL_LINES point pairs: a mesh's normals and gluSphere's GLU_LINE wire sphere.
#include "phonglab/core/model/lines.h"

#include "glu_sphere_tables.h"

namespace phonglab {

std::vector<glm::vec3> normal_lines(const Mesh& mesh, float length) {
    std::vector<glm::vec3> lines;
    lines.reserve(2 * mesh.vertices.size());
    for (const Vertex& v : mesh.vertices) {
        lines.push_back(v.position);
        lines.push_back(v.position +
                        length * v.normal);  // a zero normal (raw, at a pole) stays a zero-length line
    }
    return lines;
}

namespace {

// One GL_LINE_STRIP p0 p1 … pn as GL_LINES: (p0, p1), (p1, p2), …
void add_strip(std::vector<glm::vec3>& lines, const std::vector<glm::vec3>& strip) {
    for (std::size_t k = 0; k + 1 < strip.size(); ++k) {
        lines.push_back(strip[k]);
        lines.push_back(strip[k + 1]);
    }
}

}  // namespace

std::vector<glm::vec3> wire_sphere_lines(double radius, int slices, int stacks) {
    const GluSphereTables t = glu_sphere_tables(radius, slices, stacks);
    std::vector<glm::vec3> lines, strip;
    // GLU_LINE: the circles of latitude j = 1 … stacks−1, each closed by slice i = slices = 0 …
    for (int j = 1; j < t.stacks; ++j) {
        strip.clear();
        for (int i = 0; i <= t.slices; ++i)
            strip.push_back(
                {t.ring_radius[j] * t.sin_slice[i], t.ring_radius[j] * t.cos_slice[i], t.ring_z[j]});
        add_strip(lines, strip);
    }
    // … then the meridians i = 0 … slices−1, pole to pole.
    for (int i = 0; i < t.slices; ++i) {
        strip.clear();
        for (int j = 0; j <= t.stacks; ++j)
            strip.push_back(
                {t.sin_slice[i] * t.ring_radius[j], t.cos_slice[i] * t.ring_radius[j], t.ring_z[j]});
        add_strip(lines, strip);
    }
    return lines;
}

}  // namespace phonglab
