// Accuracy against cost, and where explicit Euler fails, on the constant-
// kernel case of validation.md section 4 (exponential start, N0 = v0 =
// beta0 = 1, to tau = 100, 1-D geometric grids of ratio 2^(1/q)).
//
//   bench_accuracy_cost OUTPUT_DIR
// writes OUTPUT_DIR/accuracy_cost.csv (every integrator setting on every
// grid: wall time, rate evaluations, L1 error in number, M0 error) and
// OUTPUT_DIR/stability.csv (explicit Euler at multiples of its CFL step
// and Dormand-Prince 5(4) over tolerances, with their costs in rate
// evaluations), and prints both tables.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "integrators/EmbeddedRungeKutta.hpp"
#include "integrators/ExplicitEuler.hpp"
#include "mechanisms/aggregation/Aggregation.hpp"
#include "mechanisms/aggregation/AnalyticKernels.hpp"
#include "support/Runs.hpp"

using namespace pbm;
using namespace pbmtest;

namespace {

const double tau = 100.0;

struct Outcome {
    bool failed = false;
    std::string failure;
    double wall = 0, l1 = 0, m0Error = 0, m1Drift = 0;
    long evaluations = 0;
};

Grid gridFor(int q)
{
    const double ratio = std::pow(2.0, 1.0 / q);
    return solidOnlyGrid(Axis::geometric(1e-4, ratio, static_cast<int>(std::ceil(std::log(2e8) / std::log(ratio))) + 1));
}

Outcome run(const Grid& grid, const Integrator& integrator)
{
    PopulationState state = stateFromCellNumbers(grid, [](double v) { return std::exp(-v); });
    const double m1 = moment(grid, state, 1);
    const ConstantKernel kernel(1.0);
    Model model;
    model.add(std::make_unique<Aggregation>(grid, 1, kernel));
    Outcome o;
    const auto start = std::chrono::steady_clock::now();
    try {
        o.evaluations = solve(model, state, 0.0, tau, integrator).evaluations;
    } catch (const IntegrationError& e) {
        o.failed = true;
        o.failure = e.what();
    }
    o.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!o.failed) {
        o.l1 = relativeL1(numbers(state), cellNumbers(grid.axis(Solid), constantKernelExponential(1.0, 1.0, tau)));
        o.m0Error = std::abs(moment(grid, state, 0) - 2.0 / (tau + 2.0)) / (2.0 / (tau + 2.0));
        o.m1Drift = std::abs(moment(grid, state, 1) + state.offGrid(0, TallySolid) - m1) / m1;
    }
    return o;
}

ExplicitEuler euler(double cfl)
{
    ExplicitEulerSettings s;
    s.cflFraction = cfl;
    return ExplicitEuler(s);
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 2) { std::printf("usage: bench_accuracy_cost OUTPUT_DIR\n"); return 2; }
    const std::string dir = argv[1];

    std::ofstream cost(dir + "/accuracy_cost.csv");
    cost << "method,setting,q,bins,wall_s,evaluations,l1_error,m0_error\n";
    std::printf("constant kernel to tau = 100: error against cost\n%-18s %9s %3s %5s %9s %6s %10s %10s\n", "method", "setting",
                "q", "bins", "wall_s", "evals", "L1", "M0 error");
    for (int q = 1; q <= 4; ++q) {
        const Grid grid = gridFor(q);
        auto record = [&](const std::string& method, double setting, const Outcome& o) {
            cost << method << ',' << setting << ',' << q << ',' << grid.binCount() << ',' << o.wall << ',' << o.evaluations
                 << ',' << o.l1 << ',' << o.m0Error << '\n';
            std::printf("%-18s %9.0e %3d %5d %9.4f %6ld %10.3e %10.3e\n", method.c_str(), setting, q, grid.binCount(), o.wall,
                        o.evaluations, o.l1, o.m0Error);
        };
        for (double cfl : {0.3, 0.1, 0.03, 0.01}) record("explicitEuler", cfl, run(grid, euler(cfl)));
        for (double tol : {1e-3, 1e-5, 1e-7, 1e-9}) record("dormandPrince54", tol, run(grid, dormandPrince(tol)));
    }

    // Stability: explicit Euler at multiples of its CFL step (cflFraction 1 is
    // the step that would empty the fastest-emptying bin) next to the
    // adaptive Dormand-Prince 5(4) over tolerances, on one axis of cost (rate
    // evaluations). A failed Euler run has no count: its cost is taken from
    // the successful runs (evaluations proportional to 1/cflFraction).
    const Grid grid = gridFor(2);
    std::ofstream stab(dir + "/stability.csv");
    stab << "method,setting,failed,evaluations,m0_error,l1_error,m1_drift\n";
    std::printf("\nstability, q = 2: explicit Euler at multiples of its CFL step; Dormand-Prince 5(4) on the same cost axis\n");
    std::printf("%-16s %8s | %-38s %6s %10s %10s %9s\n", "method", "setting", "outcome", "evals", "M0 error", "L1", "M1 drift");
    double evalsTimesCfl = 0.0;
    auto row = [&](const char* method, double setting, const Outcome& o, long evals) {
        stab << method << ',' << setting << ',' << (o.failed ? 1 : 0) << ',' << evals << ',' << o.m0Error << ',' << o.l1 << ','
             << o.m1Drift << '\n';
        const std::string status = o.failed ? "FAILS:" + o.failure.substr(14, 32) : "ok";
        std::printf("%-16s %8.2g | %-38s %6ld %10.3e %10.3e %9.1e\n", method, setting, status.c_str(), evals, o.m0Error, o.l1,
                    o.m1Drift);
    };
    for (double multiple : {0.01, 0.02, 0.05, 0.1, 0.25, 0.5, 0.75, 1.0, 1.05, 1.5, 2.0, 3.0}) {
        const Outcome e = run(grid, euler(multiple));
        if (!e.failed && evalsTimesCfl == 0.0) evalsTimesCfl = e.evaluations * multiple;
        row("explicitEuler", multiple, e, e.failed ? static_cast<long>(std::ceil(evalsTimesCfl / multiple)) : e.evaluations);
    }
    for (double tol : {1.0, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7}) {
        const Outcome r = run(grid, dormandPrince(tol));
        row("dormandPrince54", tol, r, r.evaluations);
    }
    return 0;
}
