// Multiple importance sampling heuristics (Veach & Guibas 1995; Veach's thesis, ch. 9).
// A sample drawn from technique a, with n_a samples of a and n_b of b per estimate, gets
//   weight(h, n_a p_a, n_b p_b),
// where p_a, p_b are both techniques' pdfs at that sample in the same measure. The estimator
// is then Σ_a (1/n_a) Σ_i w_a(x_i) f(x_i)/p_a(x_i), unbiased whenever the weights of all
// techniques sum to 1 at every x (tests/sampling/mis_test.cpp proves it for each heuristic).
//
// Delta techniques (the same convention as bsdfs/bsdf.h): a sample from a Dirac delta — a
// specular BSDF lobe, a point or directional light — cannot be drawn by any other technique, so
// its weight is 1 and weight() is not called for it; the other techniques' samples give the
// delta technique density 0 (its pdf() is 0 at every direction), so they keep their own weight
// against the remaining techniques. A delta's "pdf" in a sample is the coefficient of the delta
// (times the probability of choosing that lobe), never a density to put into weight().
#pragma once

#include <string_view>

namespace lumis::mis {

enum class Heuristic { balance, power, maximum, cutoff };

// Names as on the command line: balance, power, max, cutoff. Throws lumis::Error listing
// the valid names on a typo.
Heuristic heuristic_from_name(std::string_view name);
std::string_view heuristic_name(Heuristic h);

// Cutoff heuristic's α (Veach eq. 9.14): techniques whose density is below α · max are dropped.
inline constexpr float kCutoffAlpha = 0.1f;

// Weight of the technique with (count-scaled) pdf `p_self` against one other technique with
// count-scaled pdf `p_other`.
//   balance:  p_s / (p_s + p_o)                                 (Veach eq. 9.4)
//   power:    p_s² / (p_s² + p_o²)   (β = 2)                    (Veach eq. 9.12)
//   maximum:  1 if p_s > p_o, 0 if p_s < p_o (ties split 1/2)   (Veach eq. 9.13)
//   cutoff:   p_s / Σ{p ≥ α p_max} if p_s ≥ α p_max, else 0      (Veach eq. 9.14)
float weight(Heuristic h, float p_self, float p_other);

} // namespace lumis::mis
