#include "mechanisms/breakage/BreakageSelection.hpp"

#include <stdexcept>

namespace pbm {

MechanisticSelection::MechanisticSelection(const Grid& grid, const Material& material, double beta1,
                                           std::vector<BreakageCollisionData> compartments)
    : grid_(&grid), material_(material), beta1_(beta1), data_(std::move(compartments))
{
    const int classes = grid.axis(Solid).size();
    for (const auto& d : data_) {
        if (d.collisionRate.size() != classes
            || (d.measuredEnergy.size() > 0   ? d.measuredEnergy.size() != classes
                : d.specificEnergy.size() > 0 ? d.specificEnergy.size() != classes
                                              : d.meanSpeed.size() != classes))
            throw std::invalid_argument("mechanistic breakage: collision data do not match the solid classes of the grid");
        if (!(d.correction > 0.0))
            throw std::invalid_argument("mechanistic breakage: theta_cf must be positive (the rate is 1/theta_cf)");
    }
}

double MechanisticSelection::rate(int c, int bin) const
{
    const Grid& g = *grid_;
    const auto ijk = g.indices(bin);
    for (int d = 0; d < 3; ++d)
        if (!g.axis(Coordinate(d)).isAbsent() && ijk[d] == 0) return 0.0;
    const auto& data = data_[c];
    const int i = ijk[Solid];
    const double mass = material_.mass(g.solid(bin), g.liquid(bin), g.gas(bin));
    const double energy = data.measuredEnergy.size() > 0   ? data.measuredEnergy[i]
                          : data.specificEnergy.size() > 0 ? 0.5 * mass * data.specificEnergy[i]
                                                           : 0.5 * mass * data.meanSpeed[i] * data.meanSpeed[i];
    return beta1_ * data.collisionRate[i] * energy * g.volume(bin) / data.correction;
}

} // namespace pbm
