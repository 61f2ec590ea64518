// Sum and product kernels from the exponential start n0 = exp(-v)
// (N0 = v0 = 1), geometric grid of ratio 2^(1/4), Dormand-Prince 5(4).
// The initial state holds each cell's number and volume (cell average
// placement), so the sectional M0 and M1 start exact.
//
// Sum kernel beta1 (u + v), beta1 = 1, to t = 2 (T = 0.865):
//   M0 = M0(0) exp(-M1 t) (= exp(-t) up to the 5e-5 of the first cell below its
//   pivot) within 1e-4 (the sectional number rate -beta1 M0 M1 is exact, so
//   this measures the integrator), M1 conserved to 1e-12,
//   M2 = 2 exp(2t) (55x its start) within 5 %, number L1 error against the
//   Bessel solution within 1 % (measured 0.32 %). (The cell average technique over-predicts M2
//   here: measured 23 % at ratio 2^(1/2), 3.8 % at 2^(1/4), 0.4 % at 2^(1/8).)
// Product kernel beta2 u v, beta2 = 1, to tau = 0.4 (gelation at 0.5):
//   M0 = M0(0) - M1^2 tau/2 (= 1 - tau/2) within 1e-4, M1 conserved to 1e-12, M2 = 2/(1 - 2 tau)
//   within 2 % (measured 7.7 % at 2^(1/2), 0.3 % at 2^(1/4)).
#include <cmath>

#include "integrators/EmbeddedRungeKutta.hpp"
#include "mechanisms/aggregation/Aggregation.hpp"
#include "mechanisms/aggregation/AnalyticKernels.hpp"
#include "support/Check.hpp"
#include "support/Runs.hpp"

using namespace pbm;
using namespace pbmtest;

namespace {

struct Result {
    Grid grid;
    PopulationState state;
    double m0Start, m1Start;
};

Result run(double vMax, double t, const std::function<std::unique_ptr<AggregationKernel>(const Grid&)>& makeKernel)
{
    const double ratio = std::pow(2.0, 0.25);
    const int n = static_cast<int>(std::ceil(std::log(vMax / 1e-4) / std::log(ratio))) + 1;
    Grid grid = solidOnlyGrid(Axis::geometric(1e-4, ratio, n));
    PopulationState state = stateFromMoments(grid, [](double v) { return std::exp(-v); });
    const double m0 = moment(grid, state, 0), m1 = moment(grid, state, 1);
    const auto kernel = makeKernel(grid);
    Model model;
    model.add(std::make_unique<Aggregation>(grid, 1, *kernel));
    solve(model, state, 0.0, t, dormandPrince(1e-8));
    return {std::move(grid), std::move(state), m0, m1};
}

} // namespace

int main()
{
    Checks check;
    {
        const double t = 2.0;
        // The tail decays as exp(-(1 - sqrt(T))^2 v): scale 204 at t = 2.
        const Result r = run(1e4, t, [](const Grid& g) { return std::make_unique<SumKernel>(g, 1.0); });
        const double m1 = moment(r.grid, r.state, 1) + r.state.offGrid(0, TallySolid);
        check.relative("sum kernel M0 = M0(0) exp(-M1 t)", moment(r.grid, r.state, 0) + r.state.offGrid(0, TallyNumber),
                       r.m0Start * std::exp(-r.m1Start * t), 1e-4);
        check.atMost("sum kernel M1 drift (on + off grid)", std::abs(m1 - r.m1Start) / r.m1Start, 1e-12);
        check.relative("sum kernel M2 = 2 exp(2t)", moment(r.grid, r.state, 2), 2.0 * std::exp(2.0 * t), 0.05);
        const auto exact = cellNumbers(r.grid.axis(Solid), sumKernelExponential(1.0, 1.0, 1.0, t));
        check.atMost("sum kernel L1 error in number", relativeL1(numbers(r.state), exact), 0.01);
    }
    {
        const double tau = 0.4;
        const Result r = run(2e3, tau, [](const Grid& g) { return std::make_unique<ProductKernel>(g, 1.0); });
        const double m1 = moment(r.grid, r.state, 1) + r.state.offGrid(0, TallySolid);
        check.relative("product kernel M0 = M0(0) - M1^2 tau/2", moment(r.grid, r.state, 0) + r.state.offGrid(0, TallyNumber),
                       r.m0Start - r.m1Start * r.m1Start * tau / 2.0, 1e-4);
        check.atMost("product kernel M1 drift (on + off grid)", std::abs(m1 - r.m1Start) / r.m1Start, 1e-12);
        check.relative("product kernel M2 = 2/(1 - 2 tau)", moment(r.grid, r.state, 2), 2.0 / (1.0 - 2.0 * tau), 0.02);
    }
    return check.exitCode();
}
