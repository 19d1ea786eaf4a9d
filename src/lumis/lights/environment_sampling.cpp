#include "lumis/lights/environment_sampling.h"

#include "lumis/math/frame.h"
#include "lumis/math/names.h"
#include "lumis/sampling/warp.h"

namespace lumis {

namespace {
const NameTable<EnvSampling> kSampling("environment sampling",
                                       {{"uniform", EnvSampling::uniform},
                                        {"cosine", EnvSampling::cosine},
                                        {"image", EnvSampling::image},
                                        {"compensated", EnvSampling::compensated}});

bool cosine_about_normal(EnvSampling s, const Receiver& ref) {
    return s == EnvSampling::cosine && length_squared(ref.n) > 0;
}
} // namespace

EnvSampling env_sampling_from_name(std::string_view name) { return kSampling.parse(name); }
std::string_view env_sampling_name(EnvSampling s) { return kSampling.name(s); }

Vec3 sample_receiver_direction(EnvSampling s, const Receiver& ref, Vec2 u) {
    if (cosine_about_normal(s, ref)) return Frame(ref.n).to_world(sample_cosine_hemisphere(u));
    return sample_uniform_sphere(u);
}

float receiver_direction_pdf(EnvSampling s, const Receiver& ref, Vec3 wi) {
    if (cosine_about_normal(s, ref)) return cosine_hemisphere_pdf(dot(ref.n, wi));
    return uniform_sphere_pdf();
}

} // namespace lumis
