// A whole batch as the experiments ran it: the tutorial case (2 compartments,
// 8 x 8 x 8, every mechanism on, 667 g of solution at 8 g/min, 83 minutes of
// process). Runs, side by side in one process: a converged reference
// (kennedyCarpenter32 at relTol 1e-6, no splitting), the case's own setting,
// looser and tighter tolerances, and the earlier default (Strang splitting of
// Bogacki-Shampine 3(2) at 60 s, and at 5 s). For each: wall and processor
// time, steps, rejected steps, rate evaluations, and the final GMD and GSD
// with their deviation from the reference.
//
//   bench_batch CASE_DIR
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <sstream>
#include <string>
#include <vector>

#include "case/CaseDefinition.hpp"
#include "case/CaseRunner.hpp"

using namespace pbm;

namespace {

struct Setting {
    std::string label;
    IntegratorSettings integrator;
};

IntegratorSettings with(IntegratorSettings s, const std::string& method, double relTol, double splitStep)
{
    s.method = method;
    s.relTol = relTol;
    s.splitStep = splitStep;
    return s;
}

std::string number(double x)
{
    std::ostringstream out;
    out << x;
    return out.str();
}

} // namespace

int main(int argc, char** argv)
{
    if (argc < 2) { std::printf("usage: bench_batch CASE_DIR\n"); return 2; }
    CaseDefinition c = readCase(argv[1]);
    const IntegratorSettings own = c.integrator;
    std::printf("batch: %s, %g g at %g g/min (%.1f min), %d bins x %zu compartments\n", argv[1], c.recipe.totalSolution,
                c.recipe.sprayRate, c.recipe.totalSolution / c.recipe.sprayRate, c.grid->binCount(), c.compartments.size());
    const std::vector<Setting> settings = {
        {"reference: kennedyCarpenter32 relTol 1e-6", with(own, "kennedyCarpenter32", 1e-6, 0.0)},
        {"the case: " + own.method + " relTol " + number(own.relTol)
             + (own.splitStep > 0 ? " split " + number(own.splitStep) + " s" : ""),
         own},
        {"kennedyCarpenter32 relTol 1e-2", with(own, "kennedyCarpenter32", 1e-2, 0.0)},
        {"kennedyCarpenter32 relTol 3e-3", with(own, "kennedyCarpenter32", 3e-3, 0.0)},
        {"kennedyCarpenter32 relTol 1e-4", with(own, "kennedyCarpenter32", 1e-4, 0.0)},
        {"Strang, bogackiShampine32 1e-3, split 60 s", with(own, "bogackiShampine32", 1e-3, 60.0)},
        {"Strang, bogackiShampine32 1e-3, split 5 s", with(own, "bogackiShampine32", 1e-3, 5.0)},
    };
    std::printf("%-44s %7s %7s %6s %8s %11s %8s %7s %8s %8s\n", "integration", "wall_s", "cpu_s", "steps", "rejected",
                "evaluations", "GMD_um", "GSD", "dGMD_%", "dGSD_%");
    double referenceGmd = 0.0, referenceGsd = 0.0;
    for (const Setting& s : settings) {
        c.integrator = s.integrator;
        std::ostringstream log;
        const auto start = std::chrono::steady_clock::now();
        const std::clock_t cpuStart = std::clock();
        const CaseResults r = runCase(c, log);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double cpu = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
        const double gmd = r.rows.back().overall.gmd, gsd = r.rows.back().overall.gsd;
        if (referenceGmd == 0.0) {
            referenceGmd = gmd;
            referenceGsd = gsd;
        }
        std::printf("%-44s %7.3f %7.3f %6ld %8ld %11ld %8.2f %7.4f %+8.3f %+8.3f\n", s.label.c_str(), wall, cpu, r.steps.steps,
                    r.steps.rejected, r.steps.evaluations, gmd, gsd, 100.0 * (gmd / referenceGmd - 1.0),
                    100.0 * (gsd / referenceGsd - 1.0));
    }
    std::printf("targets for the case's setting: <= 1 s on one core, GMD and GSD within 0.5 %% of the reference\n");
    return 0;
}
