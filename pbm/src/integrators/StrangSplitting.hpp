#pragma once
// Strang splitting of the rate into a slow part and a fast part:
//     fast for h/2, slow for h, fast for h/2      (second order in h)
// each part advanced by an ordinary integrator with its own steps. In a fluid
// bed the exchange between compartments relaxes in about a second while
// aggregation changes the population over minutes: the cheap fast part
// (transfer, liquid addition, consolidation) then takes the many short steps
// its stability needs, and the expensive slow part (aggregation, breakage)
// takes steps of `macroStep`. Every conservation law of the parts holds for
// the split scheme.
#include "integrators/Integrator.hpp"

namespace pbm {

class StrangSplitting {
public:
    StrangSplitting(const Integrator& inner, double macroStep);
    // slowStep and fastStep carry each part's next step from call to call.
    StepReport advance(PopulationState& state, double t0, double t1, const RateFunction& slow,
                       const RateFunction& fast, double& slowStep, double& fastStep) const;

private:
    const Integrator* inner_;
    double macroStep_;
};

} // namespace pbm
