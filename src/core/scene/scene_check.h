// The checks a scene must pass, each naming the JSON pointer of the bad value: the one set of rules
// behind both parse_scene() and scene_problem(). Private to phonglab_core.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "phonglab/core/scene/scene.h"

namespace phonglab::scene_check {

// A JSON pointer (RFC 6901), built one key or index at a time.
class Pointer {
public:
    Pointer operator/(std::string_view key) const;
    Pointer operator/(std::size_t index) const;
    std::string shown() const { return path_.empty() ? "/" : path_; }  // the whole document reads "/"

private:
    std::string path_;
};

// `text` with its control characters (C0, DEL, C1) written as JSON escapes, "\u001b": a key or a
// string from a file may hold any of them, and a message must stay on one line and must not drive
// the terminal it is printed on.
std::string printable(std::string_view text);

// The first thing wrong with a scene: thrown by the checks, caught where the public API begins.
struct Problem {
    std::string pointer;
    std::string message;

    std::string shown() const { return printable(pointer + ": " + message); }
};

[[noreturn]] void fail(const Pointer& at, std::string message);

// Allowed values: closed at both ends unless lo_open; `why` is said after the interval if set.
struct Range {
    double lo;
    double hi;
    bool lo_open = false;
    const char* why = nullptr;
    bool hi_open = false;

    bool contains(double x) const { return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi); }
    std::string shown() const;  // "[0, 1]", "(0, 1000000]"
};

inline constexpr Range kUnitRange{0.0, 1.0};
inline constexpr Range kFovyRange{0.0, 180.0, true, nullptr, true};
inline constexpr Range kShininessRange{0.0, 10000.0};
inline constexpr Range kFixedFunctionShininessRange{0.0, kMaxFixedFunctionShininess, false,
                                                    "GL's limit, and the lighting model is fixed-function"};
inline constexpr Range kOrbitRadiusRange{0.0, 1e6, true};
inline constexpr Range kTessellationRange{kMinTessellation, kMaxTessellation, false,
                                          "the memory cap: the mesh is about 200 MB at 2048"};
inline constexpr Range kSphereRadiusRange{0.0, 1e3, true};
// gluSphere clamps slices and stacks to its CACHE_SIZE − 1 = 239 (glu_sphere_tables.h): a larger
// value would be drawn at 239, so it is refused instead.
inline constexpr Range kSlicesRange{3.0, 239.0, false, "gluSphere draws at most 239"};
inline constexpr Range kStacksRange{2.0, 239.0, false, "gluSphere draws at most 239"};
inline constexpr Range kNormalLengthRange{0.0, 100.0, true};
// Each backend offers only some of these (the GL context its sample counts, the exact renderer squares).
inline constexpr Range kSamplesRange{1.0, 256.0};
// The precision contract (docs/accuracy.md): the GPU computes in float, the reference in double, and
// a value either takes must draw the same on both. These are allowed as 0 or within the range.
inline constexpr Range kAttenuationRange{1e-6, 1e6, false,
                                         "the GPU's float would under- or overflow beyond it"};
inline constexpr Range kPositiveShininessRange{1e-6, 10000.0, false, "the GPU's float reads less as 0"};

// A number as a user would write it: "2", "1.5", "1e+300", "nan".
std::string number_text(double x);

// Throws unless `value` is finite and in `range`; `text` is how the value is shown (number_text by default).
void check_range(const Pointer& at, double value, const Range& range, std::optional<std::string> text = {});

// Throws unless `value` is 0 or finite and in `range`.
void check_zero_or_range(const Pointer& at, double value, const Range& range);

// The spelling of each value of an enum, as the scene file writes it.
template <class E>
struct EnumName {
    std::string_view name;
    E value;
};

inline constexpr EnumName<Shape> kShapeNames[] = {{"egg", Shape::egg}, {"sphere", Shape::sphere}};
inline constexpr EnumName<NormalMode> kNormalModeNames[] = {{"raw", NormalMode::raw},
                                                            {"fixed", NormalMode::fixed}};
inline constexpr EnumName<LightingModel> kLightingModelNames[] = {
    {"phong", LightingModel::phong}, {"fixed-function", LightingModel::fixed_function}};
inline constexpr EnumName<ShadingRate> kShadingRateNames[] = {{"fragment", ShadingRate::fragment},
                                                              {"vertex", ShadingRate::vertex},
                                                              {"surface", ShadingRate::surface}};
inline constexpr EnumName<AttenuationDistance> kAttenuationDistanceNames[] = {
    {"light", AttenuationDistance::light}, {"viewer", AttenuationDistance::viewer}};

template <class E>
std::optional<std::string_view> name_of(E value, std::span<const EnumName<E>> names) {
    for (const EnumName<E>& entry : names)
        if (entry.value == value) return entry.name;
    return std::nullopt;
}

template <class E>
std::optional<E> value_named(std::string_view name, std::span<const EnumName<E>> names) {
    for (const EnumName<E>& entry : names)
        if (entry.name == name) return entry.value;
    return std::nullopt;
}

// "\"phong\", \"fixed-function\"": the names a message offers.
template <class E>
std::string listed(std::span<const EnumName<E>> names) {
    std::string text;
    for (const EnumName<E>& entry : names)
        text += (text.empty() ? "\"" : ", \"") + std::string(entry.name) + "\"";
    return text;
}

// Every check, in the order the scene file lists its keys; throws the first Problem.
void check_scene(const Scene& scene);

}  // namespace phonglab::scene_check
