#include "mechanisms/aggregation/Aggregation.hpp"

namespace pbm {

Aggregation::Aggregation(const Grid& grid, int compartmentCount, const AggregationKernel& kernel)
    : grid_(&grid), tables_(compartmentCount), births_(grid)
{
    const int n = grid.binCount();
    for (int b = 0; b < n; ++b) pivots_.push_back({grid.solid(b), grid.liquid(b), grid.gas(b)});
    for (int c = 0; c < compartmentCount; ++c) {
        PairTable& t = tables_[c];
        t.rowStart.assign(n + 1, 0);
        for (int a = 0; a < n; ++a) {
            t.rowStart[a] = static_cast<int>(t.pairs.size());
            for (int b = a; b < n; ++b) {
                const double beta = kernel.value(c, a, b);
                if (beta == 0.0) continue;
                const int i = grid.axis(Solid).cellOf(grid.solid(a) + grid.solid(b));
                const int j = grid.axis(Liquid).cellOf(grid.liquid(a) + grid.liquid(b));
                const int k = grid.axis(Gas).cellOf(grid.gas(a) + grid.gas(b));
                t.pairs.push_back({b, i < 0 || j < 0 || k < 0 ? births_.beyondGrid() : grid.index(i, j, k),
                                   a == b ? 0.5 * beta : beta});
            }
        }
        t.rowStart[n] = static_cast<int>(t.pairs.size());
    }
}

void Aggregation::addRate(const PopulationState& state, PopulationState& rate) const
{
    const int bins = grid_->binCount();
    const Point* x = pivots_.data();
    for (int c = 0; c < state.compartmentCount(); ++c) {
        const PairTable& t = tables_[c];
        const double* number = state.number(c).data();
        double* numberRate = rate.number(c).data();
        const Pair* pairs = t.pairs.data();
        births_.clear();
        for (int a = 0; a < bins; ++a) {
            const double na = number[a];
            if (na == 0.0) continue;
            const Point xa = x[a];
            double lossA = 0.0;
            // Neighbouring partners often send their aggregates to the same
            // cell: sum those in registers and add them to the cell once.
            int cell = -1;
            double n = 0.0, s = 0.0, l = 0.0, g = 0.0;
            for (int p = t.rowStart[a]; p < t.rowStart[a + 1]; ++p) {
                const Pair pair = pairs[p];
                const int b = pair.partner;
                // Aggregation events per unit time between bins a and b: each
                // removes one granule from a and one from b and forms one.
                const double events = pair.eventRate * na * number[b];
                lossA += events;
                numberRate[b] -= events;
                if (pair.destination != cell) {
                    if (cell >= 0) births_.add(cell, n, s, l, g);
                    cell = pair.destination;
                    n = s = l = g = 0.0;
                }
                n += events;
                s += events * (xa.s + x[b].s);
                l += events * (xa.l + x[b].l);
                g += events * (xa.g + x[b].g);
            }
            if (cell >= 0) births_.add(cell, n, s, l, g);
            numberRate[a] -= lossA;
        }
        births_.placeInto(rate, c);
    }
}

} // namespace pbm
