#include "mechanisms/aggregation/MechanisticKernel.hpp"

#include <stdexcept>

namespace pbm {

MechanisticKernel::MechanisticKernel(const Grid& grid, const Material& material, double beta0,
                                     double minLiquidContent, std::vector<AggregationCollisionData> compartments)
    : grid_(&grid), material_(material), beta0_(beta0), minLiquidContent_(minLiquidContent),
      data_(std::move(compartments))
{
    const int classes = grid.axis(Solid).size();
    for (const auto& d : data_) {
        const auto square = [classes](const Eigen::MatrixXd& m) { return m.rows() == classes && m.cols() == classes; };
        if (!square(d.pairFrequency)
            || !(d.measuredEnergy.size() > 0   ? square(d.measuredEnergy)
                 : d.specificEnergy.size() > 0 ? square(d.specificEnergy)
                                               : d.meanSpeed.size() == classes))
            throw std::invalid_argument("mechanistic kernel: collision data do not match the solid classes of the grid");
        if (!(d.correction > 0.0))
            throw std::invalid_argument("mechanistic kernel: theta_cf must be positive");
    }
    for (int b = 0; b < grid.binCount(); ++b) {
        mass_.push_back(material_.mass(grid.solid(b), grid.liquid(b), grid.gas(b)));
        wet_.push_back(material_.liquidContent(grid.solid(b), grid.liquid(b)) >= minLiquidContent_);
    }
}

double MechanisticKernel::collisionEnergy(int c, int a, int b) const
{
    const Grid& g = *grid_;
    const double ma = mass_[a], mb = mass_[b];
    const double reducedMass = ma * mb / (ma + mb);
    const AggregationCollisionData& d = data_[c];
    if (d.measuredEnergy.size() > 0) return d.measuredEnergy(g.solidClass(a), g.solidClass(b));
    if (d.specificEnergy.size() > 0) return reducedMass * d.specificEnergy(g.solidClass(a), g.solidClass(b));
    const double speed = d.meanSpeed[g.solidClass(a)] + d.meanSpeed[g.solidClass(b)];
    return 0.5 * reducedMass * speed * speed;
}

double MechanisticKernel::value(int c, int a, int b) const
{
    const Grid& g = *grid_;
    if (!wet_[a] && !wet_[b]) return 0.0;
    const auto& d = data_[c];
    return beta0_ * d.correction * d.pairFrequency(g.solidClass(a), g.solidClass(b)) * collisionEnergy(c, a, b);
}

} // namespace pbm
