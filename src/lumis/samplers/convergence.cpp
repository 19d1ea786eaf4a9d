#include "lumis/samplers/convergence.h"

#include <cmath>
#include <limits>

namespace lumis {

double log_log_slope(const std::vector<double>& x, const std::vector<double>& y) {
    if (x.size() < 2) return std::numeric_limits<double>::quiet_NaN();
    double mx = 0, my = 0;
    for (size_t k = 0; k < x.size(); ++k) mx += std::log(x[k]), my += std::log(y[k]);
    mx /= double(x.size());
    my /= double(x.size());
    double sxy = 0, sxx = 0;
    for (size_t k = 0; k < x.size(); ++k) {
        const double dx = std::log(x[k]) - mx;
        sxy += dx * (std::log(y[k]) - my);
        sxx += dx * dx;
    }
    return sxy / sxx;
}

std::vector<ConvergenceCurve> rmse_curves(const PointSetGenerator& generate,
                                          const PointSetRequest& base,
                                          const std::vector<Integrand>& integrands, int sets,
                                          const std::vector<uint32_t>& ns) {
    std::vector<ConvergenceCurve> curves;
    for (Integrand f : integrands) curves.push_back({f, {}, 0});
    for (uint32_t n : ns) {
        std::vector<double> squared(integrands.size());
        for (int r = 0; r < sets; ++r) {
            PointSetRequest request = base;
            request.n = n;
            request.seed = seed_of_set(base.seed, uint32_t(r));
            const std::vector<Vec2> points = generate(request);
            for (size_t i = 0; i < integrands.size(); ++i) {
                double sum = 0;
                for (Vec2 p : points) sum += evaluate(integrands[i], p.x, p.y);
                const double error = sum / n - exact_integral(integrands[i]);
                squared[i] += error * error;
            }
        }
        for (size_t i = 0; i < integrands.size(); ++i)
            curves[i].points.push_back({n, std::sqrt(squared[i] / sets)});
    }
    for (ConvergenceCurve& c : curves) {
        std::vector<double> x, y;
        for (const ConvergencePoint& p : c.points)
            if (p.rmse > 0) x.push_back(p.n), y.push_back(p.rmse);
        c.slope = log_log_slope(x, y);
    }
    return curves;
}

} // namespace lumis
