#include "physics/CollisionScaling.hpp"

#include <stdexcept>

namespace pbm {

Eigen::MatrixXd intensiveCollisionFrequency(const Eigen::MatrixXd& pairFrequency, double particleCount)
{
    return pairFrequency * particleCount;
}

Eigen::MatrixXd pairCollisionFrequency(const Eigen::MatrixXd& intensiveFrequency, double particleCount)
{
    if (!(particleCount > 0.0)) throw std::invalid_argument("pair collision frequency needs a positive particle count");
    return intensiveFrequency / particleCount;
}

} // namespace pbm
