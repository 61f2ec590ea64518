#include "grid/Axis.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace pbm {

Axis::Axis(std::vector<double> pivots, double beyond) : pivots_(std::move(pivots)), pivotBeyondLast_(beyond) {}

Axis Axis::geometric(double coef, double base, int n)
{
    if (n < 1) throw std::invalid_argument("geometric axis needs at least one bin");
    if (!(coef > 0.0)) throw std::invalid_argument("geometric axis needs coef > 0");
    if (!(base > 1.0)) throw std::invalid_argument("geometric axis needs base > 1");
    std::vector<double> x(n);
    for (int i = 0; i < n; ++i) x[i] = coef * std::pow(base, i);
    return Axis(std::move(x), coef * std::pow(base, n));
}

Axis Axis::uniform(double first, double step, int n)
{
    if (n < 1) throw std::invalid_argument("uniform axis needs at least one bin");
    if (!(first > 0.0)) throw std::invalid_argument("uniform axis needs first > 0");
    if (!(step > 0.0)) throw std::invalid_argument("uniform axis needs step > 0");
    std::vector<double> x(n);
    for (int i = 0; i < n; ++i) x[i] = first + step * i;
    return Axis(std::move(x), first + step * n);
}

Axis Axis::absent() { return Axis({0.0}, 0.0); }

int Axis::cellOf(double x) const
{
    // A value on an edge belongs to the lower cell. On geometric grids of ratio
    // 2^(1/q) many sums of two pivots fall exactly on an edge, and rounding
    // alone would then decide the cell, so "on the edge" allows for round-off.
    const double onEdge = x * (1.0 - 1e-12);
    if (onEdge > pivots_.back()) return -1;
    int lo = 0, hi = size() - 1;
    while (lo < hi) {
        const int mid = (lo + hi) / 2;
        if (upperEdge(mid) >= onEdge) hi = mid; else lo = mid + 1;
    }
    return lo;
}

} // namespace pbm
