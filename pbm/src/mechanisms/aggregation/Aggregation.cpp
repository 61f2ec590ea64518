#include "mechanisms/aggregation/Aggregation.hpp"

namespace pbm {

Aggregation::Aggregation(const Grid& grid, int compartmentCount, const AggregationKernel& kernel)
    : grid_(&grid), tables_(compartmentCount), births_(grid)
{
    const int n = grid.binCount();
    for (int c = 0; c < compartmentCount; ++c) {
        PairTable& t = tables_[c];
        t.rowStart.assign(n + 1, 0);
        for (int a = 0; a < n; ++a) {
            t.rowStart[a] = static_cast<int>(t.partner.size());
            for (int b = a; b < n; ++b) {
                const double beta = kernel.value(c, a, b);
                if (beta == 0.0) continue;
                const int i = grid.axis(Solid).cellOf(grid.solid(a) + grid.solid(b));
                const int j = grid.axis(Liquid).cellOf(grid.liquid(a) + grid.liquid(b));
                const int k = grid.axis(Gas).cellOf(grid.gas(a) + grid.gas(b));
                t.partner.push_back(b);
                t.destination.push_back(i < 0 || j < 0 || k < 0 ? -1 : grid.index(i, j, k));
                t.eventRate.push_back(a == b ? 0.5 * beta : beta);
            }
        }
        t.rowStart[n] = static_cast<int>(t.partner.size());
    }
}

void Aggregation::addRate(const PopulationState& state, PopulationState& rate) const
{
    const Grid& grid = *grid_;
    for (int c = 0; c < state.compartmentCount(); ++c) {
        const PairTable& t = tables_[c];
        const auto number = state.number(c);
        auto numberRate = rate.number(c);
        births_.clear();
        for (int a = 0; a < grid.binCount(); ++a) {
            const double na = number[a];
            if (na == 0.0) continue;
            const double sa = grid.solid(a), la = grid.liquid(a), ga = grid.gas(a);
            double lossA = 0.0;
            for (int p = t.rowStart[a]; p < t.rowStart[a + 1]; ++p) {
                const int b = t.partner[p];
                // Aggregation events per unit time between bins a and b: each
                // removes one granule from a and one from b and forms one.
                const double events = t.eventRate[p] * na * number[b];
                lossA += events;
                numberRate[b] -= events;
                const double s = events * (sa + grid.solid(b));
                const double l = events * (la + grid.liquid(b));
                const double g = events * (ga + grid.gas(b));
                const int cell = t.destination[p];
                if (cell >= 0) {
                    births_.add(cell, events, s, l, g);
                } else {
                    rate.offGrid(c, TallyNumber) += events;
                    rate.offGrid(c, TallySolid) += s;
                    rate.offGrid(c, TallyLiquid) += l;
                    rate.offGrid(c, TallyGas) += g;
                }
            }
            numberRate[a] -= lossA;
        }
        births_.placeInto(rate, c);
    }
}

} // namespace pbm
