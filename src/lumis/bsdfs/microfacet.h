// Microfacet distributions: GGX (Trowbridge–Reitz) and Beckmann, isotropic or anisotropic, with
// Smith masking–shadowing and visible-normal sampling.
//
//   Walter, Marschner, Li & Torrance 2007, "Microfacet models for refraction through rough
//     surfaces" (D, Λ and the whole-NDF sampling D(m)·cos θm, the `full` method);
//   Heitz 2014, "Understanding the masking-shadowing function in microfacet-based BRDFs" (Λ, the
//     separable and height-correlated G, the weak white furnace test);
//   Heitz & d'Eon 2014, "Importance sampling microfacet-based BSDFs using the distribution of
//     visible normals" (the VNDF, and Beckmann's visible slopes);
//   Heitz 2018, "Sampling the GGX distribution of visible normals", JCGT 7(4) (`heitz`);
//   Dupuy & Benyoub 2023, "Sampling visible GGX normals with spherical caps" (`caps`);
//   Eto & Tokuyoshi 2023, "Bounded VNDF sampling for Smith–GGX reflections" (`bounded`).
//
// Conventions. Everything is in the local shading frame (+z the macro normal, x along the first
// tangent, where αx applies). Microfacet normals m lie in the upper hemisphere; D(m) is a density
// of normals per unit solid angle with ∫ D(m) cos θm dm = 1. The sampling routines take wo in the
// upper hemisphere (wo.z > 0): a two-sided BSDF mirrors wo there first (conductor.h).
//
// Masking. G1(w) = 1/(1 + Λ(w)) is Smith's masking of the direction w for microfacets facing it;
// the BSDFs of lumis use the height-correlated masking–shadowing G = 1/(1 + Λ(wo) + Λ(wi))
// (Heitz 2014, sec. 6), as pbrt-v4 does; the separable G1(wo)·G1(wi) is here for comparison.
//
// Anisotropy: each distribution with αx ≠ αy is the α = 1 one stretched by (αx, αy) along the
// tangents (Heitz 2014, sec. 5.3): slopes scale by α, so the samplers stretch wo, sample the
// isotropic α = 1 configuration and unstretch the normal.
//
// Visible normals. D_wo(m) = G1(wo) max(0, wo·m) D(m) / cos θo is the density of the normals
// that wo sees (Heitz & d'Eon 2014, eq. 2); it integrates to 1. VndfMethod selects how m is drawn:
//   full     m ∝ D(m) cos θm, ignoring wo: half of the normals at grazing wo face away from it;
//   heitz    exactly D_wo. GGX: Heitz 2018 (a disk sample warped onto the visible hemisphere of
//            the stretched configuration). Beckmann: Heitz & d'Eon 2014's visible slopes, whose
//            1D cdf is inverted to double precision by safeguarded Newton steps (exact, not the
//            paper's fitted initial guess);
//   caps     exactly D_wo, GGX only: the reflected direction of the stretched configuration is
//            uniform on a spherical cap (Dupuy & Benyoub 2023);
//   bounded  GGX only: the same cap shrunk to z ≥ −k·wo_s.z (Eto & Tokuyoshi 2023, eq. 5–6), which
//            cuts away normals whose reflection would go below the horizon. Its density is not
//            D_wo but D_wo·(1 + wo_s.z)/(1 + k wo_s.z) on the normals it keeps (and 0 elsewhere).
// pdf_wm(wo, m) is the density of m of the chosen method, per unit solid angle of m, and
// pdf_reflected(wo, wi) that of wi = reflect(wo, m): pdf_wm / (4 |wo·m|) (Walter 2007, eq. 14).
#pragma once

#include <string_view>

#include "lumis/math/vec.h"

namespace lumis {

enum class MicrofacetType { ggx, beckmann };
enum class VndfMethod { full, heitz, caps, bounded };

std::string_view microfacet_type_name(MicrofacetType type);
std::string_view vndf_method_name(VndfMethod method);
// Names as on the command line: full, heitz, caps, bounded. Throws lumis::Error on a typo.
VndfMethod vndf_method_from_name(std::string_view name);

// pbrt-v4's `remaproughness` (TrowbridgeReitzDistribution::RoughnessToAlpha): α = √roughness.
float roughness_to_alpha(float roughness);

class MicrofacetDistribution {
  public:
    // Throws lumis::Error for α < 0 or not finite, and for a method the type does not have
    // (caps and bounded with Beckmann).
    MicrofacetDistribution(MicrofacetType type, float alpha_x, float alpha_y,
                           VndfMethod method = VndfMethod::heitz);
    // Throws lumis::Error, naming both, if `method` is not defined for `type`.
    static void check_method(MicrofacetType type, VndfMethod method);

    MicrofacetType type() const { return type_; }
    VndfMethod method() const { return method_; }
    float alpha_x() const { return ax_; }
    float alpha_y() const { return ay_; }
    // Below this roughness a BSDF treats the surface as a perfect mirror (pbrt-v4's threshold).
    bool effectively_smooth() const { return std::max(ax_, ay_) < 1e-3f; }

    // D(m), per unit solid angle of m; 0 for m.z ≤ 0.
    float d(Vec3 m) const;
    // Smith's Λ(w) in closed form (Heitz 2014, sec. 5); even in w.z.
    float lambda(Vec3 w) const;
    float g1(Vec3 w) const { return 1.0f / (1.0f + lambda(w)); }
    float g_separable(Vec3 wo, Vec3 wi) const { return g1(wo) * g1(wi); }
    float g_height_correlated(Vec3 wo, Vec3 wi) const {
        return 1.0f / (1.0f + lambda(wo) + lambda(wi));
    }
    // The distribution of visible normals D_wo(m), wo.z > 0.
    float visible_d(Vec3 wo, Vec3 m) const;

    // A microfacet normal drawn by the method, wo.z > 0 (`full` may return one facing away).
    Vec3 sample_wm(Vec3 wo, Vec2 u) const;
    // Its density per unit solid angle of m.
    float pdf_wm(Vec3 wo, Vec3 m) const;
    // The density of wi = reflect(wo, m) per unit solid angle of wi (wo.z > 0); 0 below the
    // horizon.
    float pdf_reflected(Vec3 wo, Vec3 wi) const;

  private:
    Vec3 stretch(Vec3 w) const { return normalize(Vec3(ax_ * w.x, ay_ * w.y, w.z)); }
    Vec3 unstretch_normal(Vec3 h) const { return normalize(Vec3(ax_ * h.x, ay_ * h.y, h.z)); }
    Vec3 sample_full(Vec2 u) const;
    Vec3 sample_heitz_ggx(Vec3 wo, Vec2 u) const;
    Vec3 sample_cap(Vec3 wo, Vec2 u, float cap_z) const;
    Vec3 sample_visible_beckmann(Vec3 wo, Vec2 u) const;
    // The lowest z of bounded's cap in the stretched configuration, −k·wo_s.z (Eto & Tokuyoshi
    // 2023, eq. 5); caps uses −wo_s.z.
    float bounded_cap_z(Vec3 wo, Vec3 wo_s) const;

    MicrofacetType type_;
    float ax_, ay_;
    VndfMethod method_;
};

} // namespace lumis
