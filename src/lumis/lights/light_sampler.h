// Light selection: which light a light sample goes to. A receiver picks light k with probability
// pmf(ref, k), then samples that light; the light technique's density of a direction is
// pmf · pdf_li, in sampling and in MIS alike (the integrator asks both of this one object).
//   uniform  every emitter equally likely: pmf = 1/K over K lights, or, where several lights
//            make one emitter (the triangles of an emitting mesh), 1/E over the E emitters
//            times the light's share of its emitter (a triangle's area over its mesh's),
//            through an alias table
//   power    pmf ∝ Light::power(), through an alias table (Walker 1977; sampling/alias_table.h)
//   bvh      pmf ∝ each light's importance at the receiver, through a light BVH with
//            orientation cones (Conty Estevez & Kulla 2018; light_bvh.h): O(log K) per choice
// The receiver is an argument because the BVH's pmf depends on it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "lumis/lights/light.h"
#include "lumis/sampling/alias_table.h"

namespace lumis {

enum class LightSelection { uniform, power, bvh };
// Names as on the command line: uniform, power, bvh. Throws lumis::Error on a typo.
LightSelection light_selection_from_name(std::string_view name);
std::string_view light_selection_name(LightSelection s);
// A suggestion for a scene of `emitters` lights: the BVH pays off beyond a handful of lights
// (kManyEmitters), uniform selection below.
inline constexpr size_t kManyEmitters = 8;
LightSelection default_light_selection(size_t emitters);

class LightBvh;

struct LightChoice {
    uint32_t index;
    float pmf;
};

class LightSampler {
  public:
    LightSampler() = default;
    // With power selection and every light of power 0, selection is uniform. `uniform_share`
    // (empty, or one entry per light) is each light's part of its emitter for uniform
    // selection; the shares of one emitter sum to 1, so their sum is the number of emitters.
    LightSampler(std::span<const Light* const> lights, LightSelection selection,
                 std::span<const float> uniform_share = {});

    std::optional<LightChoice> sample(const Receiver& ref, float u) const;
    float pmf(const Receiver& ref, uint32_t index) const;
    LightSelection selection() const { return selection_; }
    size_t size() const { return count_; }

  private:
    LightSelection selection_ = LightSelection::uniform;
    size_t count_ = 0;
    std::optional<AliasTable> table_;     // power, or uniform over emitters of unequal parts
    std::shared_ptr<const LightBvh> bvh_; // immutable, shared by copies
};

} // namespace lumis
