// builtin:prism: dispersion seen through a glass prism. The camera looks through an equilateral
// prism of Schott BK7 (η(λ) the glass-BK7 table, ../shared/spectra) at a thin vertical strip of
// white light; the strip's image is spread into a spectrum along the prism's deviation, red
// deviated least. A path tracer renders this view well, since each camera path is specular up to
// the light it finds; the caustic a prism throws on a wall would need light paths.
//
// The layout is Snell's minimum deviation (PBRT 4th ed., sec. 9.3; any optics text): inside the
// prism the ray through its middle runs parallel to the base, meeting both faces at A/2 = 30°,
// and outside at θ = asin(η sin 30°) (49.3° for BK7's 1.5168 at 587.6 nm), so the deviation is
// δ = 2θ − A ≈ 38.6°, and dδ/dη = 2 sin(A/2) / cos θ ≈ 1.5 rad: from 450 to 650 nm BK7's η falls
// by 0.011, which turns the exit ray by ≈ 0.95°; the strip, 20 units beyond the prism and 25
// from the camera, appears spread by ≈ 0.76° (traced: 450, 550, 650 nm at −0.60°, −0.12°,
// +0.16° from the middle ray), ≈ 15 pixels at the default 256 × 192 and fov 10°.
// y-up; the prism's axis is y, its cross-section in the xz plane. In RGB mode the glass has the
// one η of the table's mean (the pbrt reader's rule), so the strip stays white there. The layout
// is public (prism_layout()) so that a test can trace it by Snell's law and check where the
// render puts each wavelength (tests/render/prism_snell_test.cpp).
#include <algorithm>
#include <cmath>
#include <memory>

#include "lumis/bsdfs/dielectric.h"
#include "lumis/lights/constant_environment.h"
#include "lumis/math/error.h"
#include "lumis/math/named_spectra.h"
#include "lumis/math/spectrum_to_rgb.h"
#include "lumis/scene/builtin_scenes.h"

namespace lumis {

namespace {

// The prism: apex a and base corners b, c in the xz plane, from y = −h to h, faces outward.
TriangleMesh prism(Vec3 a, Vec3 b, Vec3 c, float h) {
    const Vec3 up(0, h, 0);
    TriangleMesh m;
    m.positions = {a - up, b - up, c - up, a + up, b + up, c + up};
    m.indices = {0, 1, 2, 3, 5, 4,  // bottom, top
                 0, 3, 4, 0, 4, 1,  // entry face a–b
                 1, 4, 5, 1, 5, 2,  // base b–c
                 2, 5, 3, 2, 3, 0}; // exit face c–a
    return m;
}

// The layout, from the minimum-deviation ray of the header.
PrismLayout build_layout() {
    PrismLayout l;
    // Side 1.5, base on x = 0 facing +x, apex toward −x.
    const float side = 1.5f, height = std::sqrt(3.0f) / 2 * side;
    l.apex = Vec3(-height, 0, 0), l.base_b = Vec3(0, 0, -side / 2), l.base_c = Vec3(0, 0, side / 2);
    l.half_height = 1.0f;
    // The ray through the faces' midpoints at minimum deviation for η = 1.5168 turns by δ/2 =
    // θ − 30° at each face: in along (−sin δ/2, 0, cos δ/2), out along (sin δ/2, 0, cos δ/2).
    const float half_deviation = std::asin(1.5168f * 0.5f) - kPi / 6;
    const Vec3 in_dir(-std::sin(half_deviation), 0, std::cos(half_deviation));
    const Vec3 out_dir(-in_dir.x, 0, in_dir.z);
    const Vec3 entry = 0.5f * (l.apex + l.base_b), exit = 0.5f * (l.apex + l.base_c);
    l.eye = entry - 5.0f * in_dir, l.target = entry;
    l.fov_degrees = 10.0f, l.width = 256, l.height = 192;
    // The strip: 0.06 wide (≈ 2.6 pixels), 8 tall, 20 units beyond the exit face, facing back at
    // the prism; the camera does not see it directly (31° off its axis).
    l.strip_centre = exit + 20.0f * out_dir;
    l.strip_across = Vec3(out_dir.z, 0, -out_dir.x) * 0.03f;
    l.strip_up = Vec3(0, 4.0f, 0);
    return l;
}

std::unique_ptr<Scene> prism_scene(const SceneOptions& options, AreaEmission strip) {
    const PiecewiseLinearSpectrum* bk7 = named_spectrum("glass-BK7");
    if (!bk7) throw Error("builtin:prism needs the glass-BK7 table");
    const PrismLayout& l = prism_layout();
    auto scene = std::make_unique<Scene>(PerspectiveCamera(
        Transform::look_at(l.eye, l.target, {0, 1, 0}), l.fov_degrees, l.width, l.height));

    const float eta = reflectance_to_rgb(*bk7).luminance();
    const DielectricBsdf glass =
        DielectricBsdf(eta, MicrofacetDistribution(MicrofacetType::ggx, 0, 0))
            .with_dispersion(SceneSpectrum::named(*bk7));
    scene->add_mesh(prism(l.apex, l.base_b, l.base_c, l.half_height),
                    std::make_shared<DielectricBsdf>(glass));

    const Vec3 c = l.strip_centre, across = l.strip_across, up = l.strip_up;
    scene->add_mesh(
        TriangleMesh::quad(c - across - up, c - across + up, c + across + up, c + across - up),
        std::shared_ptr<const Bsdf>(), {}, strip);
    finish_builtin_scene(*scene, options);
    return scene;
}

} // namespace

const PrismLayout& prism_layout() {
    static const PrismLayout layout = build_layout();
    return layout;
}

std::unique_ptr<Scene> make_prism_scene(const SceneOptions& options) {
    return prism_scene(options, AreaEmission{Rgb(4.0f), options.light_sampling, true});
}

std::unique_ptr<Scene> make_prism_scene(const SceneOptions& options, const SceneSpectrum& strip) {
    // RGB mode's radiance: the reduction at the spectrum's own luminance (∫ s ȳ), as the film
    // sees the spectrum in spectral mode, less what lies outside the sRGB gamut (a narrow band's
    // negative channels), which a light cannot emit.
    const float y = float(photometric(strip.table())) * strip.scale();
    const Rgb c = illuminant_to_rgb(strip.table()) * y;
    AreaEmission e{Rgb(std::max(c.r, 0.f), std::max(c.g, 0.f), std::max(c.b, 0.f)),
                   options.light_sampling, true};
    e.spectrum = strip;
    return prism_scene(options, e);
}

} // namespace lumis
