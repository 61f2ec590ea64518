#pragma once
// One internal coordinate (solid, liquid or gas volume) discretised into
// pivots. Cell i spans [lowerEdge(i), upperEdge(i)]: the first cell starts at
// zero, neighbouring cells meet half-way between pivots, and the last cell ends
// at the last pivot, so that anything beyond the last pivot is off the grid.
#include <string>
#include <vector>

namespace pbm {

class Axis {
public:
    // x_i = coef * base^(i-1), i = 1..n (eqs 6.42-6.44).
    static Axis geometric(double coef, double base, int n);
    // x_i = first + (i-1) * step.
    static Axis uniform(double first, double step, int n);
    // A coordinate the case does not resolve (1-D and 2-D grids): one pivot at 0.
    static Axis absent();

    int size() const { return static_cast<int>(pivots_.size()); }
    bool isAbsent() const { return pivots_.size() == 1 && pivots_[0] == 0.0; }
    double pivot(int i) const { return pivots_[i]; }
    const std::vector<double>& pivots() const { return pivots_; }
    double lowerEdge(int i) const { return i == 0 ? 0.0 : 0.5 * (pivots_[i - 1] + pivots_[i]); }
    double upperEdge(int i) const { return i + 1 == size() ? pivots_[i] : 0.5 * (pivots_[i] + pivots_[i + 1]); }
    // Index of the cell that holds x (the lower one when x is on an edge), or
    // -1 when x lies beyond the last pivot.
    int cellOf(double x) const;
    // Where a particle moved out of the last pivot by growth would sit: the
    // next pivot of the same progression (used to carry off-grid growth fluxes).
    double pivotBeyondLast() const { return pivotBeyondLast_; }

private:
    explicit Axis(std::vector<double> pivots, double beyond);
    std::vector<double> pivots_;
    double pivotBeyondLast_;
};

} // namespace pbm
