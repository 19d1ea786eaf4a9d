#include "lumis/bsdfs/scaled_bsdf.h"

#include <fmt/format.h>

#include "lumis/bsdfs/scratch_buffer.h"
#include "lumis/math/error.h"
#include "lumis/math/wavelengths.h"

namespace lumis {

ScaledBsdf::ScaledBsdf(std::shared_ptr<const Bsdf> inner, float weight)
    : inner_(std::move(inner)), w_(weight) {
    if (!inner_) throw Error("scaled BSDF needs a BSDF");
    if (!(weight >= 0 && weight <= 1))
        throw Error(fmt::format("scaled BSDF: weight {} is not in [0, 1]", weight));
}

std::optional<BsdfSample> ScaledBsdf::sample(Vec3 wo, float u_lobe, Vec2 u) const {
    auto s = inner_->sample(wo, u_lobe, u);
    if (s) s->f = s->f * w_;
    return s;
}

BsdfEval ScaledBsdf::eval_pdf(Vec3 wo, Vec3 wi) const {
    BsdfEval e = inner_->eval_pdf(wo, wi);
    e.f = e.f * w_;
    return e;
}

std::string ScaledBsdf::describe() const {
    return fmt::format("{} × ({})", w_, inner_->describe());
}

const Bsdf* ScaledBsdf::at_wavelengths(const SampledWavelengths& lambda,
                                       ScratchBuffer& scratch) const {
    const Bsdf* inner = inner_->at_wavelengths(lambda, scratch);
    if (inner == inner_.get()) return this;
    // The lifted lobe lives in the scratch buffer: an aliasing pointer with no owner.
    return scratch.make<ScaledBsdf>(
        std::shared_ptr<const Bsdf>(std::shared_ptr<const Bsdf>(), inner), w_);
}

} // namespace lumis
