// The sampler registry: every name --sampler takes, the randomizations --randomize accepts for
// it, and the sampler they build, in one place. A typo lists the valid names; a randomization
// the sampler does not support names the ones it does.
//
//   independent   PCG32, every dimension fresh (the default)
//   stratified    jittered n × n per 2D request, strata permuted per dimension
//   lhs           Latin hypercube
//   cmj           correlated multi-jittered (Kensler 2013)
//   halton        global Halton sequence over the image     --randomize permute|owen|none
//   sobol         global Sobol' sequence over the image     --randomize owen|xor|none
//   padded-sobol  a shuffled (0, 2) pair per request        --randomize owen|xor|none
//   pmj02         a pool of progressive multi-jittered (0, 2) sequences (Christensen et al.
//                 2018), generated at start-up
//   zsobol        Morton-ordered pixels over one Sobol' sequence (Ahmed & Wonka 2020)
//                                                           --randomize owen|xor|none
//   bluenoise     (0, 2) sets rotated by a void-and-cluster mask (Georgiev & Fajardo 2016)
// The samplers without a --randomize list are random by construction; for the others the
// first listed is the default: owen, but permute for halton (as in pbrt-v4: Owen scrambling in
// base p costs a hash per digit, ~10x the render time of the others at low depth).
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "lumis/samplers/sampler.h"

namespace lumis {

// randomize "" takes the sampler's default. Throws lumis::Error on an unknown name or a
// randomization the sampler does not take.
std::unique_ptr<Sampler> make_sampler(std::string_view name, std::string_view randomize,
                                      uint64_t seed);

// Every sampler name, in the order above.
std::vector<std::string> sampler_names();
// The --randomize values `name` accepts (empty for the samplers random by construction).
std::vector<std::string> sampler_randomizations(std::string_view name);
// For --help: "independent|stratified|…" and one line per sampler with randomizations.
std::string sampler_help();
std::string randomize_help();

} // namespace lumis
