#include "mechanisms/growth/CoordinateAdvection.hpp"

namespace pbm {

void addAdvection(const Grid& grid, Coordinate coordinate, const Eigen::ArrayXd& velocity,
                  const PopulationState& state, int c, PopulationState& rate)
{
    const Axis& axis = grid.axis(coordinate);
    const int stride = coordinate == Solid ? grid.axis(Liquid).size() * grid.axis(Gas).size()
                       : coordinate == Liquid ? grid.axis(Gas).size() : 1;
    const auto number = state.number(c);
    auto numberRate = rate.number(c);
    for (int b = 0; b < grid.binCount(); ++b) {
        const double v = velocity[b];
        if (v == 0.0 || number[b] == 0.0) continue;
        const int i = grid.indices(b)[coordinate];
        if (v > 0.0) {
            const bool last = i + 1 == axis.size();
            const double next = last ? axis.pivotBeyondLast() : axis.pivot(i + 1);
            const double flux = number[b] * v / (next - axis.pivot(i));
            numberRate[b] -= flux;
            if (!last) {
                numberRate[b + stride] += flux;
            } else {
                double x[3] = {grid.solid(b), grid.liquid(b), grid.gas(b)};
                x[coordinate] = next;
                rate.offGrid(c, TallyNumber) += flux;
                rate.offGrid(c, TallySolid) += flux * x[0];
                rate.offGrid(c, TallyLiquid) += flux * x[1];
                rate.offGrid(c, TallyGas) += flux * x[2];
            }
        } else if (i > 0) {
            const double flux = number[b] * -v / (axis.pivot(i) - axis.pivot(i - 1));
            numberRate[b] -= flux;
            numberRate[b - stride] += flux;
        }
    }
}

} // namespace pbm
