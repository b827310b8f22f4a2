// A seeded sweep over the space of valid scenes and views, to check the accuracy claims where users
// go and not at the default camera alone: random scenes (the egg with "auto" tessellation, now and
// then the sphere) seen from touching distance to far away, above and below the poles, through
// narrow and wide fields of view, at sizes from 64² to 1024². Each case is checked twice: the GPU
// image against the CPU reference (the image match), and the auto-N GPU image against the exact one
// (the error target), both at one sample per pixel; half the cases are drawn with 4 samples per
// pixel too, and matched against the reference at 4. The GPU is a callback, so the sweep stays in core.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "phonglab/core/image/image.h"
#include "phonglab/core/image/image_compare.h"
#include "phonglab/core/image/match_level.h"
#include "phonglab/core/image/render_error.h"
#include "phonglab/core/scene/scene.h"

namespace phonglab {

struct SweepCase {
    Scene scene;  // overlays off: the exact image has none to compare with; samples 1 or 4
    int width = 0, height = 0;
};

// The index-th case of the sweep with this seed: the same on every run and machine (splitmix64).
// max_side caps the size (the test suite's slice keeps it small); sizes run from 64 to max_side.
SweepCase sweep_case(std::uint64_t seed, int index, int max_side = 1024);

// A view with several samples per pixel, judged where they change anything: the outline band's RMSE
// (outline_band_error) against the area-sampled truth, at the auto N and at N = 256. The auto N holds
// when it comes within 20 % of N = 256 (plus ½/255 for the 8-bit rounding of small bands).
struct OutlineBandCheck {
    int truth_factor = 0;  // the truth's rays per pixel along each axis (area_truth)
    std::size_t pixels = 0;
    double auto_rmse = 0.0, fine_rmse = 0.0;
    bool holds() const { return pixels == 0 || auto_rmse <= 1.2 * fine_rmse + 0.5; }
};

struct SweepResult {
    int n = 0;                     // the egg's resolved N (0 for the sphere)
    bool target_predicted = true;  // the estimate's target_met
    Comparison gpu_vs_reference;   // at 1 sample per pixel, depth ties resolved as the GPU decided them
    std::optional<Comparison> multisampled_vs_reference;  // at the scene's samples, where more than 1
    bool multisample_skipped = false;  // a 4-sample case on a context that does not offer 4
    bool egg = true;    // the error target applies (the sphere keeps gluSphere's mesh)
    RenderError error;  // the GPU image against the exact one (egg only)
    // Pixels covered, for the egg, and for the sphere where nothing was drawn: an empty mesh shows as
    // 0 of many; a view where the object covers no pixel centre shows as 0 and 0.
    std::size_t exact_covered = 0, gpu_covered = 0;
    std::optional<OutlineBandCheck> band;  // egg views with several samples per pixel
    // The ray-cast object (no mesh) against the exact image at one sample, egg and sphere alike, where
    // the context gave a ray-cast renderer: held to the auto N's error target.
    std::optional<RenderError> ray_cast_error;
    bool ray_cast_holds() const {
        if (!ray_cast_error) return true;
        // nothing to see: the exact image and the ray-cast both empty
        if (exact_covered == 0 && ray_cast_error->covered_both == 0 && ray_cast_error->coverage_mismatch == 0)
            return true;
        return ray_cast_error->silhouette_max &&
               *ray_cast_error->silhouette_max <= ErrorTarget{}.max_silhouette_deviation &&
               ray_cast_error->mean <= ErrorTarget{}.max_mean;
    }
    // Two empty images never match (they would prove nothing); in a view where the exact image is
    // empty too, the object reaches no pixel centre, all three renderers agree, and that is no failure.
    bool nothing_to_see(const Comparison& comparison) const {
        return comparison.both_empty() && exact_covered == 0;
    }
    bool holds(const Comparison& comparison) const {
        return comparison.matches() || nothing_to_see(comparison);
    }
    bool meets_outline() const {
        return error.silhouette_max && *error.silhouette_max <= ErrorTarget{}.max_silhouette_deviation;
    }
    bool meets_mean() const { return error.mean <= ErrorTarget{}.max_mean; }
    bool matches() const {
        return holds(gpu_vs_reference) && (!multisampled_vs_reference || holds(*multisampled_vs_reference));
    }
    bool passes() const {
        return matches() && (!egg || (meets_outline() && meets_mean())) && (!band || band->holds()) &&
               ray_cast_holds();
    }
};

using GpuRender = std::function<Image(const Scene& scene, int width, int height)>;

// What the GL context offers the sweep: the level its images are held to (match_level.h), its
// GL_SUBPIXEL_BITS for the conformant level, and whether it offers 4 samples per pixel (where it does
// not, a case's 4-sample check is skipped and SweepResult says so).
struct SweepContext {
    MatchLevel level = MatchLevel::exact;
    int subpixel_bits = 8;
    bool four_samples = true;
    GpuRender ray_cast;  // the same GL drawing the object ray-cast (render --backend ray-cast); empty: not checked
};

SweepResult check_case(const SweepCase& sweep_case, const GpuRender& gpu, const SweepContext& context = {});

// The OutlineBandCheck of an egg view at its samples per pixel, against area_truth at 8 rays per
// pixel each way, or 4 where the view's longer side is over 512 (the truth's cost); none for the
// sphere, a view of one sample or one whose near plane is not clear of the egg.
std::optional<OutlineBandCheck> check_outline_band(const SweepCase& sweep_case, const GpuRender& gpu);

// One line that says what the case is: "640x480 egg fixed phong/vertex 3 lights fovy 12.5 distance 0.31".
std::string describe_case(const SweepCase& sweep_case);

}  // namespace phonglab
