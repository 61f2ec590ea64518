#pragma once
// Exchange of granules between compartments (eqs 6.22-6.23 generalised to N
// compartments): rate(from, to, i) is the fraction of the granules of solid
// class i in `from` that move to `to` per second (1/s). Number, s, l and g are
// conserved exactly; off-grid tallies stay where the granules left the grid.
#include <vector>

#include "mechanisms/Mechanism.hpp"

namespace pbm {

class Transfer : public Mechanism {
public:
    // rates[from][to] has one entry per solid class; the diagonal is ignored.
    Transfer(const Grid& grid, std::vector<std::vector<Eigen::VectorXd>> rates);
    std::string name() const override { return "transfer"; }
    void addRate(const PopulationState& state, PopulationState& rate) const override;

private:
    const Grid* grid_;
    std::vector<std::vector<Eigen::VectorXd>> rates_;
};

} // namespace pbm
