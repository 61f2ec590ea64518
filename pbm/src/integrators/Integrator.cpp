#include "integrators/Integrator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pbm {

void StepReport::merge(const StepReport& o)
{
    steps += o.steps; rejected += o.rejected; evaluations += o.evaluations;
    smallestStep = std::min(smallestStep, o.smallestStep);
    largestStep = std::max(largestStep, o.largestStep);
    if (o.nextStep > 0.0) nextStep = o.nextStep;
}

StepReport Integrator::advance(PopulationState& state, double t0, double t1, const RateFunction& rate,
                               const LinearRate& linear, double firstStep) const
{
    const RateFunction whole = [&](const PopulationState& y, PopulationState& r) {
        rate(y, r);
        linear.addLinearRate(y, r);
    };
    return advance(state, t0, t1, whole, firstStep);
}

double emptyingTime(const PopulationState& state, const PopulationState& rate)
{
    const auto n = state.allNumbers();
    const auto r = rate.allNumbers();
    double t = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < n.size(); ++j)
        if (r[j] < 0.0) t = std::min(t, n[j] / -r[j]);
    return t;
}

void checkState(const PopulationState& state, double time, const std::string& integrator)
{
    const auto& v = state.values();
    for (Eigen::Index j = 0; j < v.size(); ++j) {
        if (!std::isfinite(v[j])) {
            std::ostringstream msg;
            msg << integrator << ": non-finite value in state entry " << j << " at t = " << time << " s";
            throw IntegrationError(msg.str());
        }
    }
    for (int c = 0; c < state.compartmentCount(); ++c) {
        const auto n = state.number(c);
        for (int b = 0; b < state.binCount(); ++b) {
            if (n[b] < 0.0) {
                std::ostringstream msg;
                msg << integrator << ": negative number density " << n[b] << " in compartment " << c << ", bin "
                    << b << " at t = " << time << " s (step too large for this method)";
                throw IntegrationError(msg.str());
            }
        }
    }
}

} // namespace pbm
