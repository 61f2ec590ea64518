#include "mechanisms/breakage/Breakage.hpp"

#include <algorithm>

namespace pbm {

namespace {

// Part of cell `cell` of `axis` covered by a uniform fragment on [0, parent]:
// the fraction of fragments and their mean position.
struct Segment {
    double fraction, mean;
};

Segment uniformFragmentIn(const Axis& axis, int cell, double parent)
{
    if (parent == 0.0) return {cell == 0 ? 1.0 : 0.0, 0.0}; // coordinate not resolved
    const double lo = axis.lowerEdge(cell);
    const double hi = std::min(axis.upperEdge(cell), parent);
    if (hi <= lo) return {0.0, 0.0};
    return {(hi - lo) / parent, 0.5 * (lo + hi)};
}

} // namespace

Breakage::Breakage(const Grid& grid, int compartmentCount, const BreakageSelection& selection)
    : grid_(&grid), selection_(compartmentCount, std::vector<double>(grid.binCount())), fragments_(grid.binCount()),
      births_(grid)
{
    constexpr double fragmentsPerBreak = 2.0;
    for (int c = 0; c < compartmentCount; ++c)
        for (int b = 0; b < grid.binCount(); ++b) selection_[c][b] = selection.rate(c, b);

    for (int parent = 0; parent < grid.binCount(); ++parent) {
        const auto ijk = grid.indices(parent);
        for (int i = 0; i <= ijk[0]; ++i) {
            const Segment fs = uniformFragmentIn(grid.axis(Solid), i, grid.solid(parent));
            if (fs.fraction == 0.0) continue;
            for (int j = 0; j <= ijk[1]; ++j) {
                const Segment fl = uniformFragmentIn(grid.axis(Liquid), j, grid.liquid(parent));
                if (fl.fraction == 0.0) continue;
                for (int k = 0; k <= ijk[2]; ++k) {
                    const Segment fg = uniformFragmentIn(grid.axis(Gas), k, grid.gas(parent));
                    if (fg.fraction == 0.0) continue;
                    const double n = fragmentsPerBreak * fs.fraction * fl.fraction * fg.fraction;
                    fragments_[parent].push_back({grid.index(i, j, k), n, n * fs.mean, n * fl.mean, n * fg.mean});
                }
            }
        }
    }
}

void Breakage::addRate(const PopulationState& state, PopulationState& rate) const
{
    for (int c = 0; c < state.compartmentCount(); ++c) {
        const auto number = state.number(c);
        auto numberRate = rate.number(c);
        births_.clear();
        for (int parent = 0; parent < grid_->binCount(); ++parent) {
            const double breaks = selection_[c][parent] * number[parent];
            if (breaks == 0.0) continue;
            numberRate[parent] -= breaks;
            for (const FragmentShare& f : fragments_[parent])
                births_.add(f.cell, breaks * f.number, breaks * f.solid, breaks * f.liquid, breaks * f.gas);
        }
        births_.placeInto(rate, c);
    }
}

} // namespace pbm
