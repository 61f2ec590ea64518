// Breakage with uniform binary daughters (b = 2/u), exponential start exp(-v).
//
// Pure breakage, S = v (Ziff & McGrady 1985), geometric grid 2^(1/2) from
// 1e-6, to t = 5: n = (1+t)^2 exp(-v(1+t)), M0 = 1 + t within 1e-4 (on + off
// grid: the share below the first pivot is tallied), M1 conserved to 1e-12,
// number L1 error within 2 %.
// Constant-kernel aggregation (beta0 = 1) with breakage S = S1 v, S1 = 1/8:
// N(t) = N_inf (N0 + N_inf th)/(N_inf + N0 th), th = tanh(beta0 N_inf t/2),
// N_inf = sqrt(2 S1 M1/beta0) = 0.5, at t = 10 within 1e-4, and the
// distribution stays exponential, (N^2/M1) exp(-N v/M1): L1 within 2 %.
// Stiff breakage, S = 200 v to t = 0.025 (the first case in time 200 t; the
// largest bin breaks at 1.2e4 1/s): kennedyCarpenter32 with the losses
// implicit (LinearPart) and the fragments explicit keeps M0 = 1 + 200 t
// within 1e-4, M1 to 1e-12 and L1 within 2 % (the step counts against
// explicit Dormand-Prince are printed: on this smooth problem both are bound
// by accuracy, not stability; the gain is in the study's batches, see
// README).
#include <cmath>

#include "integrators/EmbeddedRungeKutta.hpp"
#include "mechanisms/aggregation/Aggregation.hpp"
#include "mechanisms/aggregation/AnalyticKernels.hpp"
#include "mechanisms/LinearPart.hpp"
#include "mechanisms/breakage/Breakage.hpp"
#include "support/Check.hpp"
#include "support/Runs.hpp"

using namespace pbm;
using namespace pbmtest;

namespace {

Grid geometricGrid(double vMin, double vMax)
{
    const double ratio = std::sqrt(2.0);
    return solidOnlyGrid(Axis::geometric(vMin, ratio, static_cast<int>(std::ceil(std::log(vMax / vMin) / std::log(ratio))) + 1));
}


} // namespace

int main()
{
    Checks check;
    {
        const double t = 5.0;
        const Grid grid = geometricGrid(1e-6, 60.0);
        PopulationState state = stateFromMoments(grid, [](double v) { return std::exp(-v); });
        const double m1Start = moment(grid, state, 1);
        const double m0Start = moment(grid, state, 0);
        const VolumeSelection selection(grid, 1.0);
        Model model;
        model.add(std::make_unique<Breakage>(grid, 1, selection));
        solve(model, state, 0.0, t, dormandPrince(1e-8));
        const double m0 = moment(grid, state, 0) + state.offGrid(0, TallyNumber);
        // dM0/dt = M1 exactly for binary breakage with S = v.
        check.relative("Ziff-McGrady M0 = M0(0) + M1 t", m0, m0Start + m1Start * t, 1e-4);
        check.relative("Ziff-McGrady M0 = 1 + t", m0, 1.0 + t, 1e-4);
        const double m1 = moment(grid, state, 1) + state.offGrid(0, TallySolid);
        check.atMost("Ziff-McGrady M1 drift (on + off grid)", std::abs(m1 - m1Start) / m1Start, 1e-12);
        const auto exact = cellNumbers(grid.axis(Solid), ziffMcGrady(t));
        check.atMost("Ziff-McGrady L1 error in number", relativeL1(numbers(state), exact), 0.02);
        check.atMost("Ziff-McGrady number below the first pivot (tallied)", state.offGrid(0, TallyNumber), 1e-4);
    }
    {
        const double t = 10.0, s1 = 0.125, beta0 = 1.0;
        const Grid grid = geometricGrid(1e-5, 300.0);
        PopulationState state = stateFromMoments(grid, [](double v) { return std::exp(-v); });
        const double m1 = moment(grid, state, 1);
        const double n0 = moment(grid, state, 0);
        const ConstantKernel kernel(beta0);
        const VolumeSelection selection(grid, s1);
        Model model;
        model.add(std::make_unique<Aggregation>(grid, 1, kernel));
        model.add(std::make_unique<Breakage>(grid, 1, selection));
        solve(model, state, 0.0, t, dormandPrince(1e-8));
        const double nInf = std::sqrt(2.0 * s1 * m1 / beta0);
        const double th = std::tanh(beta0 * nInf * t / 2.0);
        const double nExact = nInf * (n0 + nInf * th) / (nInf + n0 * th);
        const double n = moment(grid, state, 0) + state.offGrid(0, TallyNumber);
        check.relative("aggregation + breakage N(t)", n, nExact, 1e-4);
        const auto exact = cellNumbers(grid.axis(Solid), [&](double v) { return nExact * nExact / m1 * std::exp(-nExact * v / m1); });
        check.atMost("aggregation + breakage L1 error in number", relativeL1(numbers(state), exact), 0.02);
    }
    {
        const double s1 = 200.0, t = 0.025;
        const Grid grid = geometricGrid(1e-6, 60.0);
        const PopulationState start = stateFromMoments(grid, [](double v) { return std::exp(-v); });
        const double m1Start = moment(grid, start, 1);
        const VolumeSelection selection(grid, s1);
        const Breakage breakage(grid, 1, selection);
        const LinearPart losses(grid, 1, nullptr, {breakage.lossRate(0)});
        EmbeddedRungeKuttaSettings settings;
        settings.relTol = 1e-6;
        PopulationState state = start;
        const StepReport imex = EmbeddedRungeKutta(kennedyCarpenter32(), settings)
                                    .advance(state, 0.0, t,
                                             [&](const PopulationState& y, PopulationState& r) {
                                                 r.setZero();
                                                 breakage.addBirthRate(y, r);
                                             },
                                             losses);
        const double m0 = moment(grid, state, 0) + state.offGrid(0, TallyNumber);
        check.relative("stiff breakage, losses implicit: M0 = 1 + S1 t", m0, 1.0 + s1 * t, 1e-4);
        const double m1 = moment(grid, state, 1) + state.offGrid(0, TallySolid);
        check.atMost("stiff breakage, losses implicit: M1 drift", std::abs(m1 - m1Start) / m1Start, 1e-12);
        const auto exact = cellNumbers(grid.axis(Solid), ziffMcGrady(s1 * t));
        check.atMost("stiff breakage, losses implicit: L1 error in number", relativeL1(numbers(state), exact), 0.02);
        Model model;
        model.add(std::make_unique<Breakage>(grid, 1, selection));
        PopulationState explicitState = start;
        const StepReport dp = EmbeddedRungeKutta(dormandPrince54(), settings).advance(
            explicitState, 0.0, t, [&](const PopulationState& y, PopulationState& r) { model.rate(y, r); });
        std::printf("stiff breakage to t = %g: kennedyCarpenter32 (losses implicit) %ld steps, Dormand-Prince %ld steps\n",
                    t, imex.steps + imex.rejected, dp.steps + dp.rejected);
    }
    return check.exitCode();
}
