// Test integrands on the unit square with known integrals, for measuring how fast a point set's
// quadrature error falls (`lumis points integrate`, convergence.h). They differ in smoothness,
// which is what decides the rate (Owen 1997; Mitchell 1996 on discontinuities):
//   gaussian  a smooth bump, exp(−|x − c|²/(2 s²)), s = 0.2, c = (0.45, 0.6):
//             ∫ = Π_axes s √(π/2) (erf((1 − c)/(s√2)) + erf(c/(s√2)))
//   disk      the indicator of the disk of radius 0.3 about (0.45, 0.55): ∫ = π 0.3²
//   step      the indicator of the half-plane (x − ½) cos θ + (y − ½) sin θ < 0.1, θ = 0.35 rad
//             (a straight edge at no grid angle): ∫ = area of the clipped square, exactly
//   lobe      a Phong-style lobe max(0, ω·a)^20 on the sphere, with (x, y) ↦ ω the uniform
//             sphere map z = 1 − 2x, φ = 2π y and a tilted axis a (θ = 1, φ = 2.2): smooth but
//             peaked, with a kink on a great circle. ∫ over the sphere is 2π/(e + 1) for any
//             axis, and the map's Jacobian is 4π, so ∫ over the square = 1/(2 (e + 1)) = 1/42.
// Smooth integrands reward Owen-scrambled nets (RMSE ~ N^−1.5); the two indicators are limited
// by their edges to about N^−0.75 for stratified and QMC sets.
#pragma once

#include <string_view>
#include <vector>

namespace lumis {

enum class Integrand { gaussian, disk, step, lobe };

// "gaussian", "disk", "step", "lobe"; parse throws lumis::Error listing them.
Integrand parse_integrand(std::string_view name);
std::string_view integrand_name(Integrand f);
const std::vector<Integrand>& all_integrands();

double evaluate(Integrand f, double x, double y);
double exact_integral(Integrand f);

} // namespace lumis
