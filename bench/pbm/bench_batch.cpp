// A whole batch as the experiments ran it: the tutorial case (2 compartments,
// 8 x 8 x 8, every mechanism on, 667 g of solution at 8 g/min, 83 minutes of
// process). Prints the wall time, steps and rate evaluations, and the effect of
// the splitting step on the result (GMD at the end) next to it.
//
//   bench_batch CASE_DIR
#include <chrono>
#include <cstdio>
#include <ctime>
#include <sstream>

#include "case/CaseDefinition.hpp"
#include "case/CaseRunner.hpp"

using namespace pbm;

int main(int argc, char** argv)
{
    if (argc < 2) { std::printf("usage: bench_batch CASE_DIR\n"); return 2; }
    CaseDefinition c = readCase(argv[1]);
    std::printf("batch: %s, %g g at %g g/min (%.1f min), %d bins x %zu compartments, method %s, relTol %g\n", argv[1],
                c.recipe.totalSolution, c.recipe.sprayRate, c.recipe.totalSolution / c.recipe.sprayRate,
                c.grid->binCount(), c.compartments.size(), c.integrator.method.c_str(), c.integrator.relTol);
    std::printf("%10s %8s %8s %8s %9s %12s %10s %8s\n", "splitStep", "wall_s", "cpu_s", "steps", "rejected", "evaluations", "GMD_um", "GSD");
    const double caseSplit = c.integrator.splitStep;
    // The case setting, then coarser and finer splitting; the finest shows
    // what the splitting costs in accuracy.
    for (double split : {caseSplit, 2.0 * caseSplit, 0.5 * caseSplit, caseSplit / 12.0}) {
        c.integrator.splitStep = split;
        std::ostringstream log;
        const auto start = std::chrono::steady_clock::now();
        const std::clock_t cpuStart = std::clock();
        const CaseResults r = runCase(c, log);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double cpu = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
        std::printf("%10g %8.3f %8.3f %8ld %9ld %12ld %10.2f %8.3f%s\n", split, wall, cpu, r.steps.steps, r.steps.rejected,
                    r.steps.evaluations, r.rows.back().overall.gmd, r.rows.back().overall.gsd,
                    split == caseSplit ? "   <- the case's setting (target: <= 1 s on one core)" : "");
    }
    return 0;
}
