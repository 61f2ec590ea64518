#include "redistribution/CellAverage.hpp"

#include <algorithm>
#include <cmath>

namespace pbm {

AxisSplit splitAverage(const Axis& axis, int cell, double average)
{
    const double x = axis.pivot(cell);
    if (average >= x) {
        if (cell + 1 == axis.size() || average == x) return {cell, cell, 1.0, 0.0};
        const double upperX = axis.pivot(cell + 1);
        const double w = (upperX - average) / (upperX - x);
        return {cell, cell + 1, w, 1.0 - w};
    }
    const double lowerX = cell == 0 ? 0.0 : axis.pivot(cell - 1);
    const double w = (x - average) / (x - lowerX);
    return {cell - 1, cell, w, 1.0 - w};
}

CellAverageBirths::CellAverageBirths(const Grid& grid) : grid_(&grid), packets_(grid.binCount() + 1, Packet{0, 0, 0, 0}) {}

void CellAverageBirths::clear() { std::fill(packets_.begin(), packets_.end(), Packet{0, 0, 0, 0}); }

void CellAverageBirths::placeInto(PopulationState& rate, int compartment) const
{
    const Grid& grid = *grid_;
    auto numberRate = rate.number(compartment);
    const Packet& beyond = packets_[beyondGrid()];
    rate.offGrid(compartment, TallyNumber) += beyond.number;
    rate.offGrid(compartment, TallySolid) += beyond.solid;
    rate.offGrid(compartment, TallyLiquid) += beyond.liquid;
    rate.offGrid(compartment, TallyGas) += beyond.gas;
    for (int cell = 0; cell < grid.binCount(); ++cell) {
        const Packet& p = packets_[cell];
        const double n = p.number;
        if (n == 0.0) continue;
        const auto ijk = grid.indices(cell);
        AxisSplit split[3] = {
            splitAverage(grid.axis(Solid), ijk[0], p.solid / n),
            splitAverage(grid.axis(Liquid), ijk[1], p.liquid / n),
            splitAverage(grid.axis(Gas), ijk[2], p.gas / n)};
        // A packet whose number or volumes are subnormal (about 1e-310
        // granules) has lost the digits of its average, and its weights can
        // fall outside [0, 1], which would give an empty bin a negative rate:
        // clamp them. Every other packet keeps its weights as computed (with
        // negative trial-stage densities in it they may lie outside [0, 1]),
        // which conserve number, s, l and g.
        auto subnormal = [](double v) { return std::fpclassify(v) == FP_SUBNORMAL; };
        if (subnormal(n) || subnormal(p.solid) || subnormal(p.liquid) || subnormal(p.gas))
            for (AxisSplit& a : split) {
                a.lowerWeight = std::clamp(a.lowerWeight, 0.0, 1.0);
                a.upperWeight = 1.0 - a.lowerWeight;
            }
        for (int corner = 0; corner < 8; ++corner) {
            int idx[3];
            double w = n;
            for (int d = 0; d < 3; ++d) {
                const bool up = (corner >> d) & 1;
                idx[d] = up ? split[d].upper : split[d].lower;
                w *= up ? split[d].upperWeight : split[d].lowerWeight;
            }
            if (w == 0.0) continue;
            if (idx[0] >= 0 && idx[1] >= 0 && idx[2] >= 0) {
                numberRate[grid.index(idx[0], idx[1], idx[2])] += w;
            } else {
                rate.offGrid(compartment, TallyNumber) += w;
                rate.offGrid(compartment, TallySolid) += w * (idx[0] < 0 ? 0.0 : grid.axis(Solid).pivot(idx[0]));
                rate.offGrid(compartment, TallyLiquid) += w * (idx[1] < 0 ? 0.0 : grid.axis(Liquid).pivot(idx[1]));
                rate.offGrid(compartment, TallyGas) += w * (idx[2] < 0 ? 0.0 : grid.axis(Gas).pivot(idx[2]));
            }
        }
    }
}

} // namespace pbm
