#include "lumis/bsdfs/mixture.h"

#include "lumis/bsdfs/scratch_buffer.h"
#include "lumis/math/error.h"
#include "lumis/math/wavelengths.h"

namespace lumis {

MixtureBsdf::MixtureBsdf(std::shared_ptr<const Bsdf> a, std::shared_ptr<const Bsdf> b)
    : a_(std::move(a)), b_(std::move(b)) {
    if (!a_ || !b_) throw Error("mixture BSDF needs two lobes");
    const float wa = a_->albedo_estimate(), wb = b_->albedo_estimate();
    q_ = (wa + wb > 0) ? wa / (wa + wb) : 0.5f;
}

Spectrum MixtureBsdf::eval(Vec3 wo, Vec3 wi) const { return a_->eval(wo, wi) + b_->eval(wo, wi); }

std::optional<BsdfSample> MixtureBsdf::sample(Vec3 wo, float u_lobe, Vec2 u) const {
    const bool pick_a = u_lobe < q_;
    const Bsdf& lobe = pick_a ? *a_ : *b_;
    const Bsdf& other = pick_a ? *b_ : *a_;
    const float q = pick_a ? q_ : 1.0f - q_;
    // Rescale u_lobe to [0,1) so a nested mixture can reuse it for its own choice.
    const float u_rest = pick_a ? u_lobe / q_ : (u_lobe - q_) / (1.0f - q_);
    auto s = lobe.sample(wo, std::min(u_rest, 0x1.fffffep-1f), u);
    if (!s) return std::nullopt;
    if (s->specular()) {
        // A delta lobe's direction has probability zero under the other lobe (bsdf.h).
        s->pdf *= q;
        return s;
    }
    // The sampled lobe already returned its own f and pdf; add the other lobe's.
    const BsdfEval o = other.eval_pdf(wo, s->wi);
    s->f += o.f;
    s->pdf = q * s->pdf + (1.0f - q) * o.pdf;
    if (s->pdf <= 0) return std::nullopt;
    return s;
}

float MixtureBsdf::pdf(Vec3 wo, Vec3 wi) const {
    return q_ * a_->pdf(wo, wi) + (1.0f - q_) * b_->pdf(wo, wi);
}

BsdfEval MixtureBsdf::eval_pdf(Vec3 wo, Vec3 wi) const {
    const BsdfEval a = a_->eval_pdf(wo, wi), b = b_->eval_pdf(wo, wi);
    return {a.f + b.f, q_ * a.pdf + (1.0f - q_) * b.pdf};
}

float MixtureBsdf::albedo_estimate() const { return a_->albedo_estimate() + b_->albedo_estimate(); }

std::string MixtureBsdf::describe() const { return a_->describe() + " + " + b_->describe(); }

namespace {
// A lobe that lives in the scratch buffer: the aliasing constructor with an empty owner points at
// it without taking ownership or touching a reference count.
std::shared_ptr<const Bsdf> borrowed(const Bsdf* b) { return {std::shared_ptr<const Bsdf>(), b}; }
} // namespace

const Bsdf* MixtureBsdf::at_wavelengths(const SampledWavelengths& lambda,
                                        ScratchBuffer& scratch) const {
    const Bsdf* a = a_->at_wavelengths(lambda, scratch);
    const Bsdf* b = b_->at_wavelengths(lambda, scratch);
    if (a == a_.get() && b == b_.get()) return this;
    return scratch.make<MixtureBsdf>(borrowed(a), borrowed(b));
}

} // namespace lumis
