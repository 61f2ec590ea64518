#include "mechanisms/LinearPart.hpp"

#include <stdexcept>

#include "mechanisms/transfer/Transfer.hpp"

namespace pbm {

LinearPart::LinearPart(const Grid& grid, int compartmentCount, const Transfer* transfer,
                       std::vector<Eigen::VectorXd> losses)
    : grid_(&grid), compartments_(compartmentCount), transfer_(transfer), losses_(std::move(losses))
{
    if (!losses_.empty() && static_cast<int>(losses_.size()) != compartmentCount)
        throw std::invalid_argument("linear part: one vector of loss rates per compartment");
    for (const auto& loss : losses_)
        if (loss.size() != grid.binCount()) throw std::invalid_argument("linear part: one loss rate per bin");
    const int classes = grid.axis(Solid).size();
    for (int i = 0; i < classes; ++i)
        generators_.push_back(transfer ? transfer->generator(i)
                                       : Eigen::MatrixXd::Zero(compartmentCount, compartmentCount));
}

void LinearPart::addLinearRate(const PopulationState& y, PopulationState& rate) const
{
    if (transfer_) transfer_->addRate(y, rate);
    for (int c = 0; c < static_cast<int>(losses_.size()); ++c)
        rate.number(c) -= losses_[c].cwiseProduct(y.number(c));
}

void LinearPart::solveShifted(double a, const PopulationState& rhs, PopulationState& y) const
{
    const int n = compartments_;
    y.values() = rhs.values(); // off-grid tallies are not part of L
    Eigen::MatrixXd m(n, n);
    Eigen::VectorXd column(n);
    for (int b = 0; b < grid_->binCount(); ++b) {
        m = Eigen::MatrixXd::Identity(n, n) - a * generators_[grid_->solidClass(b)];
        for (int c = 0; c < static_cast<int>(losses_.size()); ++c) m(c, c) += a * losses_[c][b];
        for (int c = 0; c < n; ++c) column[c] = rhs.number(c)[b];
        column = m.partialPivLu().solve(column);
        for (int c = 0; c < n; ++c) y.number(c)[b] = column[c];
    }
}

} // namespace pbm
