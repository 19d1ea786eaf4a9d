#include "lumis/materials/mix_material.h"

#include <bit>

#include <fmt/format.h>

#include "lumis/math/error.h"
#include "lumis/sampling/rng.h"

namespace lumis {

namespace {
uint32_t bits(float f) { return std::bit_cast<uint32_t>(f); }
} // namespace

MixMaterial::MixMaterial(std::shared_ptr<const Material> first,
                         std::shared_ptr<const Material> second, float amount)
    : m_{std::move(first), std::move(second)}, amount_(constant_texture(amount)) {
    if (!(amount >= 0 && amount <= 1))
        throw Error(fmt::format("mix amount must be in [0, 1], got {}", amount));
}

MixMaterial::MixMaterial(std::shared_ptr<const Material> first,
                         std::shared_ptr<const Material> second,
                         std::shared_ptr<const FloatTexture> amount)
    : m_{std::move(first), std::move(second)}, amount_(std::move(amount)) {}

int MixMaterial::choose(const SurfaceInteraction& si) const {
    const float amount = amount_->evaluate(TextureEvalContext(si));
    if (amount <= 0) return 0;
    if (amount >= 1) return 1;
    const uint64_t h = hash_values(bits(si.p.x), bits(si.p.y), bits(si.p.z), bits(si.wo.x),
                                   bits(si.wo.y), bits(si.wo.z));
    const float u = float(h >> 40) * 0x1p-24f; // uniform in [0, 1)
    return u < amount ? 1 : 0;
}

const Bsdf* MixMaterial::bsdf(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                              ScratchBuffer& scratch) const {
    const Material* m = m_[choose(si)].get();
    return m ? m->bsdf(si, lambda, scratch) : nullptr;
}

ShadingPoint MixMaterial::shade(const SurfaceInteraction& si, const SampledWavelengths& lambda,
                                ScratchBuffer& scratch) const {
    const Material* m = m_[choose(si)].get();
    return m ? m->shade(si, lambda, scratch) : ShadingPoint{nullptr, si.ns};
}

bool MixMaterial::needs_parametrisation() const {
    return !amount_->is_constant() || (m_[0] && m_[0]->needs_parametrisation()) ||
           (m_[1] && m_[1]->needs_parametrisation());
}

std::string MixMaterial::describe() const {
    const std::string a = m_[0] ? m_[0]->describe() : "black";
    const std::string b = m_[1] ? m_[1]->describe() : "black";
    if (!amount_->is_constant()) return fmt::format("mix (textured amount of {} and {})", a, b);
    const float amount = amount_->evaluate({});
    return fmt::format("mix ({:.3g} of {}, {:.3g} of {})", 1 - amount, a, amount, b);
}

} // namespace lumis
