#pragma once
// Aggregation (eqs 6.24-6.26) with the cell average technique.
//
// Everything that does not change between rate evaluations is precomputed
// once per kernel: the list of bin pairs with a non-zero kernel, each pair's
// kernel value (with the 1/2 of a pair of identical bins folded in) and the
// cell its aggregate falls in. One evaluation is then a single pass over that
// table. Rebuild the mechanism when the kernel's inputs change.
#include <vector>

#include "mechanisms/Mechanism.hpp"
#include "mechanisms/aggregation/AggregationKernel.hpp"
#include "redistribution/CellAverage.hpp"

namespace pbm {

class Aggregation : public Mechanism {
public:
    Aggregation(const Grid& grid, int compartmentCount, const AggregationKernel& kernel);
    std::string name() const override { return "aggregation"; }
    void addRate(const PopulationState& state, PopulationState& rate) const override;
    std::size_t pairCount(int compartment) const { return tables_[compartment].pairs.size(); }

private:
    struct Pair {
        int partner;      // b
        int destination;  // cell of the aggregate (beyondGrid() when off the grid)
        double eventRate; // beta(a,b), halved when a == b
    };
    struct PairTable {
        std::vector<int> rowStart; // pairs (a, b >= a) of bin a: [rowStart[a], rowStart[a+1])
        std::vector<Pair> pairs;
    };
    struct Point {
        double s, l, g;
    };
    const Grid* grid_;
    std::vector<Point> pivots_; // bin coordinates, packed for the inner loop
    std::vector<PairTable> tables_;
    mutable CellAverageBirths births_; // scratch space, reused between evaluations
};

} // namespace pbm
