#pragma once
// Helpers shared by the verification tests: 1-D grids and states from a
// density, and moments along the solid axis.
#include <vector>

#include "grid/Grid.hpp"
#include "integrators/EmbeddedRungeKutta.hpp"
#include "mechanisms/Mechanism.hpp"
#include "redistribution/CellAverage.hpp"
#include "state/PopulationState.hpp"
#include "support/Analytic.hpp"

namespace pbmtest {

inline pbm::Grid solidOnlyGrid(pbm::Axis solid) { return pbm::Grid(std::move(solid), pbm::Axis::absent(), pbm::Axis::absent()); }

// One compartment holding the number of each cell of the solid axis at its
// pivot (the projection the L1 errors are measured against).
inline pbm::PopulationState stateFromCellNumbers(const pbm::Grid& grid, const Density& n)
{
    pbm::PopulationState state(grid.binCount(), 1);
    const std::vector<double> cells = cellNumbers(grid.axis(pbm::Solid), n);
    for (int b = 0; b < grid.binCount(); ++b) state.number(0)[b] = cells[b];
    return state;
}

// One compartment holding a density along the solid axis: the number and
// volume of each cell are placed on the pivots by the cell average technique,
// so the sectional M1 equals that of the density and M0 does up to the share
// of the first cell below its pivot (for moment checks).
inline pbm::PopulationState stateFromMoments(const pbm::Grid& grid, const Density& n)
{
    pbm::PopulationState state(grid.binCount(), 1);
    pbm::CellAverageBirths cells(grid);
    const pbm::Axis& axis = grid.axis(pbm::Solid);
    for (int b = 0; b < grid.binCount(); ++b) {
        const double number = integrate(n, axis.lowerEdge(b), axis.upperEdge(b));
        const double volume = integrate([&](double v) { return v * n(v); }, axis.lowerEdge(b), axis.upperEdge(b));
        cells.add(b, number, volume, 0.0, 0.0);
    }
    cells.placeInto(state, 0);
    // The share of the first cell placed at the origin is not a granule on
    // the grid; the state starts with the granules it holds.
    for (int e = 0; e < pbm::tallySize; ++e) state.offGrid(0, pbm::TallyEntry(e)) = 0.0;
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

inline pbm::EmbeddedRungeKutta dormandPrince(double relTol)
{
    pbm::EmbeddedRungeKuttaSettings settings;
    settings.relTol = relTol;
    return pbm::EmbeddedRungeKutta(pbm::dormandPrince54(), settings);
}

inline pbm::StepReport solve(const pbm::Model& model, pbm::PopulationState& state, double t0, double t1,
                             const pbm::Integrator& integrator)
{
    return integrator.advance(state, t0, t1,
                              [&](const pbm::PopulationState& y, pbm::PopulationState& r) { model.rate(y, r); });
}

} // namespace pbmtest
