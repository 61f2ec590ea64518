#pragma once
// Helpers shared by the verification tests: 1-D grids and states from a
// density, and moments along the solid axis.
#include <vector>

#include "grid/Grid.hpp"
#include "integrators/Integrator.hpp"
#include "mechanisms/Mechanism.hpp"
#include "state/PopulationState.hpp"
#include "support/Analytic.hpp"

namespace pbmtest {

inline pbm::Grid solidOnlyGrid(pbm::Axis solid) { return pbm::Grid(std::move(solid), pbm::Axis::absent(), pbm::Axis::absent()); }

// One compartment holding the cell integrals of a density along the solid axis.
inline pbm::PopulationState stateFromDensity(const pbm::Grid& grid, const Density& n)
{
    pbm::PopulationState state(grid.binCount(), 1);
    const std::vector<double> cells = cellNumbers(grid.axis(pbm::Solid), n);
    for (int b = 0; b < grid.binCount(); ++b) state.number(0)[b] = cells[b];
    return state;
}

inline std::vector<double> numbers(const pbm::PopulationState& state, int compartment = 0)
{
    const auto n = state.number(compartment);
    return std::vector<double>(n.data(), n.data() + n.size());
}

// sum N v^k over the grid of compartment 0 (v the total volume of a bin).
inline double moment(const pbm::Grid& grid, const pbm::PopulationState& state, int k)
{
    double m = 0.0;
    for (int b = 0; b < grid.binCount(); ++b) m += state.number(0)[b] * std::pow(grid.volume(b), k);
    return m;
}

inline pbm::StepReport solve(const pbm::Model& model, pbm::PopulationState& state, double t0, double t1,
                             const pbm::Integrator& integrator)
{
    return integrator.advance(state, t0, t1,
                              [&](const pbm::PopulationState& y, pbm::PopulationState& r) { model.rate(y, r); });
}

} // namespace pbmtest
