#pragma once
// The solid x liquid x gas grid of one compartment. Bin b = (i, j, k) is
// stored at index (i * nl + j) * ng + k.
#include <array>
#include <vector>

#include "grid/Axis.hpp"

namespace pbm {

enum Coordinate { Solid = 0, Liquid = 1, Gas = 2 };

class Grid {
public:
    Grid(Axis solid, Axis liquid, Axis gas);

    const Axis& axis(Coordinate c) const { return axes_[c]; }
    int binCount() const { return binCount_; }
    int index(int i, int j, int k) const { return (i * axes_[Liquid].size() + j) * axes_[Gas].size() + k; }
    std::array<int, 3> indices(int bin) const { return ijk_[bin]; }

    // Coordinates of each bin's pivot.
    double solid(int bin) const { return s_[bin]; }
    double liquid(int bin) const { return l_[bin]; }
    double gas(int bin) const { return g_[bin]; }
    double coordinate(Coordinate c, int bin) const { return c == Solid ? s_[bin] : c == Liquid ? l_[bin] : g_[bin]; }
    double volume(int bin) const { return s_[bin] + l_[bin] + g_[bin]; }
    // Volume-equivalent diameter d = (6V/pi)^(1/3).
    double diameter(int bin) const { return d_[bin]; }
    int solidClass(int bin) const { return ijk_[bin][Solid]; }

private:
    std::array<Axis, 3> axes_;
    int binCount_;
    std::vector<double> s_, l_, g_, d_;
    std::vector<std::array<int, 3>> ijk_;
};

double volumeEquivalentDiameter(double volume);

} // namespace pbm
