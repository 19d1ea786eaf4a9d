#include "lumis/lights/light_sampler.h"

#include <algorithm>
#include <cmath>

#include "lumis/lights/light_bvh.h"
#include "lumis/math/error.h"
#include "lumis/math/names.h"

namespace lumis {

namespace {
const NameTable<LightSelection> kSelections("light selection",
                                            {{"uniform", LightSelection::uniform},
                                             {"power", LightSelection::power},
                                             {"bvh", LightSelection::bvh}});
} // namespace

LightSelection light_selection_from_name(std::string_view name) { return kSelections.parse(name); }

std::string_view light_selection_name(LightSelection s) { return kSelections.name(s); }

LightSelection default_light_selection(size_t emitters) {
    return emitters > kManyEmitters ? LightSelection::bvh : LightSelection::uniform;
}

LightSampler::LightSampler(std::span<const Light* const> lights, LightSelection selection,
                           std::span<const float> uniform_share)
    : selection_(selection), count_(lights.size()) {
    if (lights.empty()) return;
    if (selection == LightSelection::bvh) bvh_ = std::make_shared<const LightBvh>(lights);
    if (selection == LightSelection::power) {
        std::vector<float> power(lights.size());
        for (size_t i = 0; i < lights.size(); ++i) {
            const float p = lights[i]->power();
            power[i] = std::isfinite(p) && p > 0 ? p : 0.0f;
        }
        if (*std::max_element(power.begin(), power.end()) > 0) table_.emplace(power);
    }
    // Uniform over emitters: a table only when the parts differ (else 1/K is the same pmf).
    const bool equal_parts =
        uniform_share.empty() || std::all_of(uniform_share.begin(), uniform_share.end(),
                                             [&](float s) { return s == uniform_share.front(); });
    if (selection == LightSelection::uniform && !equal_parts) {
        if (uniform_share.size() != lights.size())
            throw Error("light sampler: one uniform share per light expected");
        table_.emplace(uniform_share);
    }
}

std::optional<LightChoice> LightSampler::sample(const Receiver& ref, float u) const {
    if (bvh_) return bvh_->sample(ref, u);
    if (count_ == 0) return std::nullopt;
    if (table_) {
        const DiscreteSample s = table_->sample(u);
        return LightChoice{uint32_t(s.index), s.pmf};
    }
    const size_t k = std::min(size_t(u * float(count_)), count_ - 1);
    return LightChoice{uint32_t(k), 1.0f / float(count_)};
}

float LightSampler::pmf(const Receiver& ref, uint32_t index) const {
    if (bvh_) return bvh_->pmf(ref, index);
    if (index >= count_) return 0;
    return table_ ? table_->pmf(int(index)) : 1.0f / float(count_);
}

} // namespace lumis
