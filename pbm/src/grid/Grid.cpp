#include "grid/Grid.hpp"

#include <cmath>

namespace pbm {

double volumeEquivalentDiameter(double volume) { return std::cbrt(6.0 * volume / M_PI); }

Grid::Grid(Axis solid, Axis liquid, Axis gas)
    : axes_{std::move(solid), std::move(liquid), std::move(gas)},
      binCount_(axes_[0].size() * axes_[1].size() * axes_[2].size())
{
    s_.resize(binCount_); l_.resize(binCount_); g_.resize(binCount_); d_.resize(binCount_); ijk_.resize(binCount_);
    const int ng = axes_[Gas].size(), nl = axes_[Liquid].size();
    for (int b = 0; b < binCount_; ++b) {
        ijk_[b] = {b / (nl * ng), (b / ng) % nl, b % ng};
        const auto& ijk = ijk_[b];
        s_[b] = axes_[Solid].pivot(ijk[0]);
        l_[b] = axes_[Liquid].pivot(ijk[1]);
        g_[b] = axes_[Gas].pivot(ijk[2]);
        d_[b] = volumeEquivalentDiameter(volume(b));
    }
}


} // namespace pbm
