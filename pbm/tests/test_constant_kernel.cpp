// Constant kernel (validation.md section 4), N0 = v0 = beta0 = 1, so tau = t.
//
// Exponential start to tau = 100 on geometric grids of ratio 2^(1/q):
//   q = 2: M1 (on + off grid) conserved to 1e-12, M0 = 2/(tau+2) within 1e-3
//          (embedded Dormand-Prince), number L1 error within 2 % (published
//          cell average: about 1.5 %), M2 = 2 + tau within 2 % (published: 1 %);
//   q = 2, 3, 4: observed order of the L1 error at least 1.8;
//   q = 2, explicit Euler at 3 % of its CFL step: runs to the end (the tail
//          of the exponential start holds subnormal numbers of granules,
//          which must not give an empty bin a negative rate), M1 kept to
//          1e-12, M0 within 2 % (first order: 1.5 %).
// Monodisperse start on a uniform grid (sums land on pivots, so the sectional
// equations are the discrete Smoluchowski equations): N_k = (tau/2)^(k-1) /
// (1 + tau/2)^(k+1) for k = 1..10 at tau = 4 within 1e-6 relative.
#include <cmath>

#include "integrators/EmbeddedRungeKutta.hpp"
#include "integrators/ExplicitEuler.hpp"
#include "mechanisms/aggregation/Aggregation.hpp"
#include "mechanisms/aggregation/AnalyticKernels.hpp"
#include "support/Check.hpp"
#include "support/Runs.hpp"

using namespace pbm;
using namespace pbmtest;

namespace {

struct ExponentialRun {
    double l1, m0, m1Drift, m2;
    long steps;
};

ExponentialRun runExponential(int q, double tau, const Integrator& integrator = dormandPrince(1e-8))
{
    // From 1e-4 (number below it is 1e-4 of the total) to 2e4 (the tail at
    // tau = 100 decays as exp(-2x/102): nothing reaches the end).
    const double ratio = std::pow(2.0, 1.0 / q);
    const int n = static_cast<int>(std::ceil(std::log(2e8) / std::log(ratio))) + 1;
    const Grid grid = solidOnlyGrid(Axis::geometric(1e-4, ratio, n));
    PopulationState state = stateFromCellNumbers(grid, [](double v) { return std::exp(-v); });
    const double m1Start = moment(grid, state, 1);

    const ConstantKernel kernel(1.0);
    Model model;
    model.add(std::make_unique<Aggregation>(grid, 1, kernel));
    const StepReport report = solve(model, state, 0.0, tau, integrator);

    const std::vector<double> exact = cellNumbers(grid.axis(Solid), constantKernelExponential(1.0, 1.0, tau));
    ExponentialRun r;
    r.l1 = relativeL1(numbers(state), exact);
    r.m0 = moment(grid, state, 0);
    r.m1Drift = std::abs(moment(grid, state, 1) + state.offGrid(0, TallySolid) - m1Start) / m1Start;
    r.m2 = moment(grid, state, 2);
    r.steps = report.steps;
    std::printf("q = %d: %d bins, %ld steps, L1 = %.4e\n", q, n, r.steps, r.l1);
    return r;
}

} // namespace

int main()
{
    Checks check;
    const double tau = 100.0;
    const ExponentialRun q2 = runExponential(2, tau);
    check.atMost("q=2 M1 drift (relative, on + off grid)", q2.m1Drift, 1e-12);
    check.relative("q=2 M0 = 2/(tau+2)", q2.m0, 2.0 / (tau + 2.0), 1e-3);
    check.atMost("q=2 L1 error in number", q2.l1, 0.02);
    check.relative("q=2 M2 = 2 + tau", q2.m2, 2.0 + tau, 0.02);

    const ExponentialRun q3 = runExponential(3, tau);
    const ExponentialRun q4 = runExponential(4, tau);
    check.atMost("q=4 L1 error in number", q4.l1, q2.l1);
    const double order = std::log(q2.l1 / q4.l1) / std::log(2.0);
    std::printf("L1: q=2 %.4e, q=3 %.4e, q=4 %.4e\n", q2.l1, q3.l1, q4.l1);
    check.atLeast("observed order of convergence, q = 2 to 4", order, 1.8);

    {
        ExplicitEulerSettings settings;
        settings.cflFraction = 0.03;
        bool completed = true;
        ExponentialRun euler{};
        try {
            euler = runExponential(2, tau, ExplicitEuler(settings));
        } catch (const IntegrationError& e) {
            std::printf("explicit Euler: %s\n", e.what());
            completed = false;
        }
        check.isTrue("q=2 explicit Euler at cflFraction 0.03 runs to tau = 100", completed);
        if (completed) {
            check.atMost("q=2 explicit Euler: M1 drift", euler.m1Drift, 1e-12);
            check.relative("q=2 explicit Euler: M0 = 2/(tau+2)", euler.m0, 2.0 / (tau + 2.0), 0.02);
        }
    }

    // Monodisperse start.
    const int kMax = 120;
    const Grid grid = solidOnlyGrid(Axis::uniform(1.0, 1.0, kMax));
    PopulationState state(grid.binCount(), 1);
    state.number(0)[0] = 1.0;
    const ConstantKernel kernel(1.0);
    Model model;
    model.add(std::make_unique<Aggregation>(grid, 1, kernel));
    EmbeddedRungeKuttaSettings settings;
    settings.relTol = 1e-10;
    const double tauMono = 4.0;
    solve(model, state, 0.0, tauMono, EmbeddedRungeKutta(dormandPrince54(), settings));
    for (int k = 1; k <= 10; ++k) {
        const double exact = std::pow(tauMono / 2, k - 1) / std::pow(1 + tauMono / 2, k + 1);
        check.relative("monodisperse N_" + std::to_string(k) + " at tau = 4", state.number(0)[k - 1], exact, 1e-6);
    }
    return check.exitCode();
}
