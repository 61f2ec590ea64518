#include "integrators/StrangSplitting.hpp"

#include <cmath>

namespace pbm {

StrangSplitting::StrangSplitting(const Integrator& inner, double macroStep) : inner_(&inner), macroStep_(macroStep)
{
    if (!(macroStep > 0.0)) throw std::invalid_argument("Strang splitting: macroStep must be positive");
}

StepReport StrangSplitting::advance(PopulationState& state, double t0, double t1, const RateFunction& slow,
                                    const RateFunction& fast, double& slowStep, double& fastStep) const
{
    StepReport report;
    const int steps = std::max(1, static_cast<int>(std::ceil((t1 - t0) / macroStep_ - 1e-9)));
    const double h = (t1 - t0) / steps;
    for (int n = 0; n < steps; ++n) {
        const double t = t0 + n * h;
        const auto part = [&](double from, double to, const RateFunction& f, double& step) {
            const StepReport r = inner_->advance(state, from, to, f, step);
            if (r.nextStep > 0.0) step = r.nextStep;
            report.merge(r);
        };
        part(t, t + 0.5 * h, fast, fastStep);
        part(t, t + h, slow, slowStep);
        part(t + 0.5 * h, t + h, fast, fastStep);
    }
    return report;
}

} // namespace pbm
