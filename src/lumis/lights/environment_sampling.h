// How an environment light draws its directions (--env-sampling), shared by the constant and
// the image environment. Every mode is unbiased; they differ in variance:
//   uniform      directions uniform on the sphere, pdf 1/(4π);
//   cosine       cosine-weighted about the receiver's normal, pdf cos θ / π (none below it; a
//                receiver with no normal, a point in a medium, gets uniform directions);
//   image        by the map's radiance (image_environment.h); a constant map is uniform;
//   compensated  by the map minus its mean (image_environment.h); a constant map, which has
//                nothing above its mean, is uniform.
#pragma once

#include <string_view>

#include "lumis/lights/light.h"

namespace lumis {

enum class EnvSampling { uniform, cosine, image, compensated };

// Names as on the command line: uniform, cosine, image, compensated.
EnvSampling env_sampling_from_name(std::string_view name);
std::string_view env_sampling_name(EnvSampling s);

// The direction and density of the modes that look only at the receiver (uniform, cosine).
Vec3 sample_receiver_direction(EnvSampling s, const Receiver& ref, Vec2 u);
float receiver_direction_pdf(EnvSampling s, const Receiver& ref, Vec3 wi);

} // namespace lumis
