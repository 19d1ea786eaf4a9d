#include "lumis/math/sampled_spectrum_to_rgb.h"

#include "lumis/math/densely_sampled_spectrum.h"

namespace lumis {
namespace {

struct MatchingFunctions {
    DenselySampledSpectrum x, y, z;
};

const MatchingFunctions& matching_functions() {
    static const MatchingFunctions m{DenselySampledSpectrum(cie::tables().x_bar),
                                     DenselySampledSpectrum(cie::tables().y_bar),
                                     DenselySampledSpectrum(cie::tables().z_bar)};
    return m;
}

} // namespace

cie::Xyz to_xyz(const Spectrum& radiance, const SampledWavelengths& lambda) {
    const MatchingFunctions& m = matching_functions();
    cie::Xyz xyz{};
    const float value[kSpectrumSamples] = {radiance.r, radiance.g, radiance.b, radiance.l3};
    for (int i = 0; i < kSpectrumSamples; ++i) {
        if (lambda.pdf(i) == 0) continue;
        const double l = lambda.lambda(i), f = value[i] / double(lambda.pdf(i));
        xyz[0] += m.x(l) * f, xyz[1] += m.y(l) * f, xyz[2] += m.z(l) * f;
    }
    for (double& c : xyz) c /= kSpectrumSamples;
    return xyz;
}

Rgb to_linear_srgb(const Spectrum& radiance, const SampledWavelengths& lambda) {
    const auto rgb = cie::xyz_to_linear_srgb(to_xyz(radiance, lambda));
    return {float(rgb[0]), float(rgb[1]), float(rgb[2])};
}

} // namespace lumis
