// The light BVH: light selection whose probabilities follow each light's likely contribution to
// the receiver, in O(log n) per choice (Conty Estevez & Kulla 2018, "Importance Sampling of
// Many Lights with Adaptive Tree Splitting"; PBRT 4th ed., sec. 12.6.3, BVHLightSampler; without
// the adaptive splitting: one light per choice).
//
// Build. Every light with bounds (Light::bounds(), light_bounds.h) and φ > 0 is a leaf; the tree
// is built top-down, each node split in two along one axis where the cost
//   cost(side) = φ · M_Ω · area(box) · K_r,  K_r = (the node's longest extent) / (its extent on
//   the split axis)
// summed over both sides is least, among 12 buckets of the centroids on each of the three axes
// (Conty & Kulla, sec. 4.4: the surface area heuristic with power and the orientation measure
// M_Ω; K_r discourages thin slabs). Nodes are stored depth first in 28 bytes: the first child
// follows its parent, the second child's index is stored; the box is quantized to 16 bits per
// coordinate inside the root's box, the cone axis to an octahedral 2 × 16 bits, cos θ_o and
// cos θ_e to 15 bits — each rounded outward (the axis's rounding error is added to θ_o), so a
// stored node bounds at least what it holds and a zero importance still proves "no light here".
//
// Sampling. From the root, the receiver's importance of both children (LightBounds::importance)
// chooses one, with probability I_a / (I_a + I_b); the number u is remapped into [0, 1) after
// each choice (sample reuse, sampling/discrete_sample.h), so one u descends the whole tree. The
// pmf of the light reached is the product of the choices. When both children have importance 0
// nothing below can light the receiver; the choice then goes by φ instead, so the pmfs of all
// lights always sum to 1 (the sample is wasted, as it would be anyway, but never lost).
//
// Lights without bounds (infinite and distant lights) are chosen beside the tree, uniformly, with
// total probability #unbounded / (#unbounded + 1) — the tree counts as one more light (as in
// pbrt-v4) — or with probability 1 when the tree is empty or its root has importance 0 at the
// receiver. Lights of zero power are never chosen (pmf 0): they emit nothing.
//
// pmf(ref, k) walks from the root to k's leaf along k's bit trail (bit d: the second child at
// depth d), computing the same probabilities as sample() in the same order, so it returns
// exactly the pmf sample() reported for k — which MIS needs to stay unbiased.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "lumis/lights/light.h"
#include "lumis/lights/light_sampler.h"

namespace lumis {

class LightBvh {
  public:
    explicit LightBvh(std::span<const Light* const> lights);

    // u in [0, 1). nullopt only when no light can be chosen at all.
    std::optional<LightChoice> sample(const Receiver& ref, float u) const;
    float pmf(const Receiver& ref, uint32_t index) const;

    // The bounds stored at light k's leaf, as the tree decodes them (nullopt for a light not in
    // the tree): they must hold the light's own bounds (the tests check the rounding).
    std::optional<LightBounds> leaf_bounds(uint32_t index) const;
    size_t node_count() const { return nodes_.size(); }
    int depth() const { return depth_; }

  private:
    struct Node {
        float phi;
        uint32_t child_or_light; // interior: the second child's index; leaf: the light's index
        uint32_t w_oct;          // the cone axis, octahedral, 16 + 16 bits
        uint16_t q_lo[3], q_hi[3];
        uint16_t q_cos_o; // 15 bits, and the top bit: leaf
        uint16_t q_cos_e; // 15 bits, and the top bit: two-sided
        bool leaf() const { return (q_cos_o & 0x8000u) != 0; }
    };
    struct Item;

    // Orders items[begin, end) so that [begin, mid) and [mid, end) are the two children; mid.
    static size_t split(std::vector<Item>& items, size_t begin, size_t end, int depth);
    LightBounds build(std::vector<Item>& items, size_t begin, size_t end, uint64_t trail,
                      int depth);
    Node encode(const LightBounds& b, bool leaf, uint32_t child_or_light) const;
    LightBounds decode(const Node& node) const;
    float importance(const Node& node, const Receiver& ref) const;
    // The probability of descending into the first child of the interior node at `index`.
    double first_child_probability(uint32_t index, const Receiver& ref) const;
    // The total probability of the lights beside the tree at this receiver.
    double unbounded_probability(const Receiver& ref) const;

    enum class Role : uint8_t { none, tree, unbounded };
    std::vector<Node> nodes_;
    std::vector<Role> role_;      // per light index
    std::vector<uint64_t> trail_; // per light index (tree lights)
    std::vector<uint32_t> unbounded_;
    Bounds3 root_box_;
    int depth_ = 0;
};

} // namespace lumis
