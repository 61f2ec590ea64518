#include "mechanisms/consolidation/Consolidation.hpp"

#include <algorithm>
#include <stdexcept>

#include "mechanisms/growth/CoordinateAdvection.hpp"

namespace pbm {

double Consolidation::gasRate(double s, double l, double g, double rateConstant, double minPorosity)
{
    const double drive = l - minPorosity * s / (1.0 - minPorosity) + g;
    return std::min(0.0, -rateConstant * ((s + l + g) * (1.0 - minPorosity) / s) * drive);
}

Consolidation::Consolidation(const Grid& grid, int compartmentCount, double rateConstant, double minPorosity)
    : grid_(&grid), compartments_(compartmentCount), velocity_(grid.binCount())
{
    if (grid.axis(Gas).isAbsent()) throw std::invalid_argument("consolidation needs a gas coordinate in the grid");
    if (rateConstant < 0.0) throw std::invalid_argument("consolidation: negative rate constant");
    if (!(minPorosity >= 0.0 && minPorosity < 1.0)) throw std::invalid_argument("consolidation: eps_min outside [0, 1)");
    for (int b = 0; b < grid.binCount(); ++b)
        velocity_[b] = gasRate(grid.solid(b), grid.liquid(b), grid.gas(b), rateConstant, minPorosity);
}

void Consolidation::addRate(const PopulationState& state, PopulationState& rate) const
{
    for (int c = 0; c < compartments_; ++c) addAdvection(*grid_, Gas, velocity_, state, c, rate);
}

} // namespace pbm
