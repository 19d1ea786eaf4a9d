#include "lumis/lights/light_bvh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "lumis/sampling/discrete_sample.h"

namespace lumis {

namespace {

constexpr int kBuckets = 12;
// Below this depth the build splits at the median, so no trail needs more than 32 + 31 bits.
constexpr int kMaxCostDepth = 32;
constexpr double kBelowOne = 0x1.fffffffffffffp-1; // the largest double below 1

float surface_area(const Bounds3& b) {
    const Vec3 e = b.hi - b.lo;
    return 2 * (e.x * e.y + e.y * e.z + e.z * e.x);
}

float max_component(Vec3 v) { return std::max({v.x, v.y, v.z}); }

// The cost of one side of a split (Conty Estevez & Kulla 2018, sec. 4.4), without K_r.
float cost(const LightBounds& b) { return b.phi * b.orientation_measure() * surface_area(b.box); }

int bucket_of(float c, float lo, float width) {
    return std::clamp(int((c - lo) / width * kBuckets), 0, kBuckets - 1);
}

// Quantization inside [lo, hi]: (1 − t)·lo + t·hi is exactly lo at t = 0 and hi at t = 1.
float dequantize(uint32_t q, uint32_t steps, float lo, float hi) {
    const float t = float(q) / float(steps);
    return (1 - t) * lo + t * hi;
}
// The largest q whose value is ≤ x, and the smallest whose value is ≥ x (x in [lo, hi]).
uint16_t quantize_down(float x, float lo, float hi) {
    if (!(hi > lo)) return 0;
    int q = std::clamp(int(std::floor((x - lo) / (hi - lo) * 65535.0f)), 0, 65535);
    while (q > 0 && dequantize(uint32_t(q), 65535, lo, hi) > x) --q;
    return uint16_t(q);
}
uint16_t quantize_up(float x, float lo, float hi) {
    if (!(hi > lo)) return 0;
    int q = std::clamp(int(std::ceil((x - lo) / (hi - lo) * 65535.0f)), 0, 65535);
    while (q < 65535 && dequantize(uint32_t(q), 65535, lo, hi) < x) ++q;
    return uint16_t(q);
}
// A cosine in [−1, 1] to 15 bits, rounded down (a wider cone).
uint16_t quantize_cos_down(float c) {
    int q = std::clamp(int(std::floor((c + 1) * 0.5f * 32767.0f)), 0, 32767);
    while (q > 0 && dequantize(uint32_t(q), 32767, -1, 1) > c) --q;
    return uint16_t(q);
}

// The octahedral map of the unit sphere onto the square [−1, 1]² (Meyer et al. 2010, "On
// floating-point normal vectors"): project onto |x| + |y| + |z| = 1 and fold the lower half out.
Vec2 fold(Vec2 v) {
    return {(1 - std::abs(v.y)) * std::copysign(1.0f, v.x),
            (1 - std::abs(v.x)) * std::copysign(1.0f, v.y)};
}
uint32_t encode_octahedral(Vec3 w) {
    const float l1 = std::abs(w.x) + std::abs(w.y) + std::abs(w.z);
    Vec2 v(w.x / l1, w.y / l1);
    if (w.z < 0) v = fold(v);
    const auto q = [](float x) {
        return uint32_t(std::lround(std::clamp((x + 1) * 0.5f, 0.0f, 1.0f) * 65535.0f));
    };
    return q(v.x) | (q(v.y) << 16);
}
Vec3 decode_octahedral(uint32_t bits) {
    Vec2 v(dequantize(bits & 0xffffu, 65535, -1, 1), dequantize(bits >> 16, 65535, -1, 1));
    const float z = 1 - std::abs(v.x) - std::abs(v.y);
    if (z < 0) v = fold(v);
    return normalize(Vec3(v.x, v.y, z));
}

} // namespace

struct LightBvh::Item {
    uint32_t light;
    LightBounds bounds;
    Vec3 centroid;
};

LightBvh::LightBvh(std::span<const Light* const> lights)
    : role_(lights.size(), Role::none), trail_(lights.size(), 0) {
    std::vector<Item> items;
    for (uint32_t i = 0; i < lights.size(); ++i) {
        const auto b = lights[i]->bounds();
        if (!b) {
            unbounded_.push_back(i);
            role_[i] = Role::unbounded;
        } else if (b->phi > 0 && std::isfinite(b->phi) && !b->box.empty()) {
            items.push_back({i, *b, b->box.center()});
            root_box_.expand(b->box);
            role_[i] = Role::tree;
        }
    }
    if (items.empty()) return;
    nodes_.reserve(2 * items.size() - 1);
    build(items, 0, items.size(), 0, 0);
}

size_t LightBvh::split(std::vector<Item>& items, size_t begin, size_t end, int depth) {
    Bounds3 box, centroids;
    for (size_t i = begin; i < end; ++i) {
        box.expand(items[i].bounds.box);
        centroids.expand(items[i].centroid);
    }
    const Vec3 extent = box.hi - box.lo, spread = centroids.hi - centroids.lo;
    float best = std::numeric_limits<float>::infinity();
    int best_dim = -1, best_bucket = 0;
    for (int dim = 0; dim < 3 && depth < kMaxCostDepth; ++dim) {
        if (!(spread[dim] > 0)) continue;
        std::array<LightBounds, kBuckets> bucket{};
        std::array<size_t, kBuckets> count{};
        for (size_t i = begin; i < end; ++i) {
            const int k = bucket_of(items[i].centroid[dim], centroids.lo[dim], spread[dim]);
            bucket[k] = unite(bucket[k], items[i].bounds);
            ++count[k];
        }
        // Right-hand sides for every split, then one sweep from the left.
        std::array<LightBounds, kBuckets> right{};
        right[kBuckets - 1] = bucket[kBuckets - 1];
        for (int k = kBuckets - 2; k >= 0; --k) right[k] = unite(bucket[k], right[k + 1]);
        const float kr = max_component(extent) / extent[dim];
        LightBounds left;
        size_t left_count = 0;
        for (int k = 0; k + 1 < kBuckets; ++k) {
            left = unite(left, bucket[k]);
            left_count += count[k];
            if (left_count == 0 || left_count == end - begin) continue;
            const float c = kr * (cost(left) + cost(right[k + 1]));
            if (c < best) best = c, best_dim = dim, best_bucket = k;
        }
    }
    if (best_dim >= 0 && best > 0 && std::isfinite(best)) {
        const auto mid = std::partition(
            items.begin() + long(begin), items.begin() + long(end), [&](const Item& it) {
                return bucket_of(it.centroid[best_dim], centroids.lo[best_dim], spread[best_dim]) <=
                       best_bucket;
            });
        return size_t(mid - items.begin());
    }
    // No useful cost (coincident centroids, lights of no extent, a very deep tree): halve by
    // count along the axis of widest spread.
    const int dim =
        spread.x >= spread.y && spread.x >= spread.z ? 0 : (spread.y >= spread.z ? 1 : 2);
    const size_t mid = (begin + end) / 2;
    std::nth_element(
        items.begin() + long(begin), items.begin() + long(mid), items.begin() + long(end),
        [dim](const Item& a, const Item& b) { return a.centroid[dim] < b.centroid[dim]; });
    return mid;
}

LightBounds LightBvh::build(std::vector<Item>& items, size_t begin, size_t end, uint64_t trail,
                            int depth) {
    depth_ = std::max(depth_, depth);
    const size_t index = nodes_.size();
    nodes_.emplace_back();
    if (end - begin == 1) {
        const Item& it = items[begin];
        trail_[it.light] = trail;
        nodes_[index] = encode(it.bounds, true, it.light);
        return it.bounds;
    }
    const size_t mid = split(items, begin, end, depth);
    const LightBounds a = build(items, begin, mid, trail, depth + 1);
    const auto second = uint32_t(nodes_.size());
    const LightBounds b = build(items, mid, end, trail | (uint64_t(1) << depth), depth + 1);
    const LightBounds both = unite(a, b);
    nodes_[index] = encode(both, false, second);
    return both;
}

LightBvh::Node LightBvh::encode(const LightBounds& b, bool leaf, uint32_t child_or_light) const {
    Node n{};
    n.phi = b.phi;
    n.child_or_light = child_or_light;
    for (int d = 0; d < 3; ++d) {
        n.q_lo[d] = quantize_down(b.box.lo[d], root_box_.lo[d], root_box_.hi[d]);
        n.q_hi[d] = quantize_up(b.box.hi[d], root_box_.lo[d], root_box_.hi[d]);
    }
    n.w_oct = encode_octahedral(b.w);
    // θ_o grows by the angle the stored axis is off, so the stored cone holds the exact one.
    float cos_o = -1;
    if (b.cos_theta_o > -1) {
        const double theta = std::acos(std::clamp(double(b.cos_theta_o), -1.0, 1.0)) +
                             angle_between(decode_octahedral(n.w_oct), b.w) + 1e-6;
        if (theta < kPi) cos_o = cos_rounded_down(theta);
    }
    n.q_cos_o = uint16_t(quantize_cos_down(cos_o) | (leaf ? 0x8000u : 0u));
    n.q_cos_e = uint16_t(quantize_cos_down(b.cos_theta_e) | (b.two_sided ? 0x8000u : 0u));
    return n;
}

LightBounds LightBvh::decode(const Node& n) const {
    LightBounds b;
    for (int d = 0; d < 3; ++d) {
        b.box.lo[d] = dequantize(n.q_lo[d], 65535, root_box_.lo[d], root_box_.hi[d]);
        b.box.hi[d] = dequantize(n.q_hi[d], 65535, root_box_.lo[d], root_box_.hi[d]);
    }
    b.phi = n.phi;
    b.w = decode_octahedral(n.w_oct);
    b.cos_theta_o = dequantize(n.q_cos_o & 0x7fffu, 32767, -1, 1);
    b.cos_theta_e = dequantize(n.q_cos_e & 0x7fffu, 32767, -1, 1);
    b.two_sided = (n.q_cos_e & 0x8000u) != 0;
    return b;
}

std::optional<LightBounds> LightBvh::leaf_bounds(uint32_t index) const {
    if (index >= role_.size() || role_[index] != Role::tree) return std::nullopt;
    uint64_t trail = trail_[index];
    uint32_t i = 0;
    for (; !nodes_[i].leaf(); trail >>= 1) i = trail & 1 ? nodes_[i].child_or_light : i + 1;
    return decode(nodes_[i]);
}

float LightBvh::importance(const Node& node, const Receiver& ref) const {
    return decode(node).importance(ref.p, ref.n);
}

double LightBvh::first_child_probability(uint32_t index, const Receiver& ref) const {
    const Node& a = nodes_[index + 1];
    const Node& b = nodes_[nodes_[index].child_or_light];
    const double ia = importance(a, ref), ib = importance(b, ref);
    if (ia + ib > 0) return ia / (ia + ib);
    // Nothing below can light the receiver: choose by power, so the pmfs still sum to 1.
    return double(a.phi) / (double(a.phi) + double(b.phi));
}

double LightBvh::unbounded_probability(const Receiver& ref) const {
    if (unbounded_.empty()) return 0;
    if (nodes_.empty() || !(importance(nodes_[0], ref) > 0)) return 1;
    const auto n = double(unbounded_.size());
    return n / (n + 1);
}

std::optional<LightChoice> LightBvh::sample(const Receiver& ref, float u_in) const {
    double u = clamp_unit(u_in);
    const double p_unbounded = unbounded_probability(ref);
    if (u < p_unbounded) {
        const size_t n = unbounded_.size();
        const size_t k = std::min(size_t(u / p_unbounded * double(n)), n - 1);
        return LightChoice{unbounded_[k], float(p_unbounded / double(n))};
    }
    if (nodes_.empty()) return std::nullopt;
    u = std::min((u - p_unbounded) / (1 - p_unbounded), kBelowOne);
    double pmf = 1 - p_unbounded;
    uint32_t i = 0;
    while (!nodes_[i].leaf()) {
        const double p = first_child_probability(i, ref);
        if (u < p) {
            u = std::min(u / p, kBelowOne);
            pmf *= p;
            i = i + 1;
        } else {
            u = std::min((u - p) / (1 - p), kBelowOne);
            pmf *= 1 - p;
            i = nodes_[i].child_or_light;
        }
    }
    return LightChoice{nodes_[i].child_or_light, float(pmf)};
}

float LightBvh::pmf(const Receiver& ref, uint32_t index) const {
    if (index >= role_.size() || role_[index] == Role::none) return 0;
    const double p_unbounded = unbounded_probability(ref);
    if (role_[index] == Role::unbounded) return float(p_unbounded / double(unbounded_.size()));
    // The same products as sample(), in the same order, along the light's trail.
    double pmf = 1 - p_unbounded;
    uint64_t trail = trail_[index];
    uint32_t i = 0;
    while (!nodes_[i].leaf()) {
        const double p = first_child_probability(i, ref);
        if (trail & 1) {
            pmf *= 1 - p;
            i = nodes_[i].child_or_light;
        } else {
            pmf *= p;
            i = i + 1;
        }
        trail >>= 1;
    }
    return float(pmf);
}

} // namespace lumis
