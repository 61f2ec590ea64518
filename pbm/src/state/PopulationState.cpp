#include "state/PopulationState.hpp"

namespace pbm {

PopulationState::PopulationState(int binCount, int compartmentCount)
    : bins_(binCount), compartments_(compartmentCount),
      values_(Eigen::VectorXd::Zero(binCount * compartmentCount + tallySize * compartmentCount))
{
}

Totals gridTotals(const Grid& grid, const PopulationState& state, int compartment)
{
    Totals t;
    const auto n = state.number(compartment);
    for (int b = 0; b < grid.binCount(); ++b) {
        t.number += n[b];
        t.solid += n[b] * grid.solid(b);
        t.liquid += n[b] * grid.liquid(b);
        t.gas += n[b] * grid.gas(b);
    }
    return t;
}

Totals inventory(const Grid& grid, const PopulationState& state)
{
    Totals t;
    for (int c = 0; c < state.compartmentCount(); ++c) {
        const Totals g = gridTotals(grid, state, c);
        t.number += g.number + state.offGrid(c, TallyNumber);
        t.solid += g.solid + state.offGrid(c, TallySolid);
        t.liquid += g.liquid + state.offGrid(c, TallyLiquid);
        t.gas += g.gas + state.offGrid(c, TallyGas);
    }
    return t;
}

} // namespace pbm
