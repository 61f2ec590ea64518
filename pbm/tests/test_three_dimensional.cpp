// Three-dimensional (s, l, g) aggregation on a ratio-2 grid in each
// coordinate, 12 x 12 x 12 bins from 2^-6 to 2^5, from
// n0 = N0/(s0 l0 g0) exp(-s/s0 - l/l0 - g/g0) with s0 = l0 = g0 = 1/4, N0 = 1
// (so nothing reaches the end of the grid), Dormand-Prince 5(4).
//
// Constant kernel, beta0 = 1, to tau = 2. With sectional initial moments:
//   M000 = 2 M000(0)/(2 + M000(0) tau) within 1e-6 (exact sectional rate);
//   M100, M010, M001 conserved to 1e-12 (on + off grid);
//   dM_(ei+ej)/dt = beta0 M_ei M_ej: M110 - M110(0) = M100 M010 tau within
//   5 %; M200 - M200(0) equal to that of a 1-D run on the same axis within 2 %
//   (the cell average technique over-predicts a pure second moment on a
//   ratio-2 grid, by about 24 % here, in 1-D and 3-D alike);
//   M111/M111(0) against the published 1 + 3 tau + 1.5 tau^2 within 15 %
//   (measured 9.8 %, the same coarse-grid effect).
// Sum kernel of the total volume, beta1 (V_a + V_b), beta1 = 1, to t = 0.4
// (beta1 M1 t = 0.3):
//   the marginal in V obeys the 1-D equation, so M0 = M0(0) exp(-beta1 M1 t)
//   within 1e-6 and M2(V) = M2(0) exp(2 beta1 M1 t) within 10 % (coarse-grid
//   over-prediction as above, about 5 %).
// Both runs: off-grid number below 1e-6.
#include <cmath>

#include "integrators/EmbeddedRungeKutta.hpp"
#include "mechanisms/aggregation/Aggregation.hpp"
#include "mechanisms/aggregation/AnalyticKernels.hpp"
#include "support/Check.hpp"
#include "support/Runs.hpp"

using namespace pbm;
using namespace pbmtest;

namespace {

struct Moments3 {
    double m000 = 0, m100 = 0, m010 = 0, m001 = 0, m110 = 0, m200 = 0, m111 = 0, vol1 = 0, vol2 = 0;
};

Moments3 moments(const Grid& grid, const PopulationState& state)
{
    Moments3 m;
    for (int b = 0; b < grid.binCount(); ++b) {
        const double n = state.number(0)[b], s = grid.solid(b), l = grid.liquid(b), g = grid.gas(b);
        m.m000 += n; m.m100 += n * s; m.m010 += n * l; m.m001 += n * g;
        m.m110 += n * s * l; m.m200 += n * s * s; m.m111 += n * s * l * g;
        m.vol1 += n * (s + l + g); m.vol2 += n * (s + l + g) * (s + l + g);
    }
    return m;
}

// (1/x0^3) exp(-(s+l+g)/x0) placed cell by cell with the cell average technique.
PopulationState exponentialStart(const Grid& grid, double x0)
{
    auto number = [=](const Axis& a, int i) { return std::exp(-a.lowerEdge(i) / x0) - std::exp(-a.upperEdge(i) / x0); };
    auto first = [=](const Axis& a, int i) {
        auto f = [=](double x) { return -(x + x0) * std::exp(-x / x0); }; // antiderivative of (x/x0) e^(-x/x0)
        return f(a.upperEdge(i)) - f(a.lowerEdge(i));
    };
    CellAverageBirths cells(grid);
    for (int b = 0; b < grid.binCount(); ++b) {
        const auto ijk = grid.indices(b);
        const double ns = number(grid.axis(Solid), ijk[0]), nl = number(grid.axis(Liquid), ijk[1]),
                     ng = number(grid.axis(Gas), ijk[2]);
        cells.add(b, ns * nl * ng, first(grid.axis(Solid), ijk[0]) * nl * ng, ns * first(grid.axis(Liquid), ijk[1]) * ng,
                  ns * nl * first(grid.axis(Gas), ijk[2]));
    }
    PopulationState state(grid.binCount(), 1);
    cells.placeInto(state, 0);
    for (int e = 0; e < tallySize; ++e) state.offGrid(0, TallyEntry(e)) = 0.0; // not granules on the grid
    return state;
}


} // namespace

int main()
{
    Checks check;
    const Axis axis = Axis::geometric(std::pow(2.0, -6), 2.0, 12);
    const Grid grid(axis, axis, axis);
    {
        const double tau = 2.0;
        PopulationState state = exponentialStart(grid, 0.25);
        const PopulationState initial = state;
        const Moments3 m0 = moments(grid, state);
        const ConstantKernel kernel(1.0);
        Model model;
        model.add(std::make_unique<Aggregation>(grid, 1, kernel));
        solve(model, state, 0.0, tau, dormandPrince(1e-7));
        const Moments3 m = moments(grid, state);
        check.relative("3-D constant M000", m.m000 + state.offGrid(0, TallyNumber), 2 * m0.m000 / (2 + m0.m000 * tau), 1e-6);
        check.relative("3-D constant M100 conserved", m.m100 + state.offGrid(0, TallySolid), m0.m100, 1e-12);
        check.relative("3-D constant M010 conserved", m.m010 + state.offGrid(0, TallyLiquid), m0.m010, 1e-12);
        check.relative("3-D constant M001 conserved", m.m001 + state.offGrid(0, TallyGas), m0.m001, 1e-12);
        check.relative("3-D constant dM110 = M100 M010 tau", m.m110 - m0.m110, m0.m100 * m0.m010 * tau, 0.05);
        // On a ratio-2 grid the cell average technique over-predicts the growth
        // of a pure second moment (it splits packets between x and 2x): the
        // s-marginal of the 3-D run must show the same error as a 1-D run on
        // the same axis, whose marginal equation is the same.
        const Grid line = solidOnlyGrid(axis);
        PopulationState lineState(line.binCount(), 1);
        for (int b = 0; b < grid.binCount(); ++b) lineState.number(0)[grid.indices(b)[0]] += initial.number(0)[b];
        const double lineM2Start = moment(line, lineState, 2);
        Model lineModel;
        lineModel.add(std::make_unique<Aggregation>(line, 1, kernel));
        solve(lineModel, lineState, 0.0, tau, dormandPrince(1e-7));
        check.relative("3-D constant dM200 = 1-D run's dM2 on the same axis", m.m200 - m0.m200,
                       moment(line, lineState, 2) - lineM2Start, 0.02);
        std::printf("dM200 against the analytical M100^2 tau: %.3f (cell average on a ratio-2 grid)\n",
                    (m.m200 - m0.m200) / (m0.m100 * m0.m100 * tau));
        check.relative("3-D constant M111/M111(0) = 1 + 3 tau + 1.5 tau^2", m.m111 / m0.m111, 1 + 3 * tau + 1.5 * tau * tau, 0.15);
        check.atMost("3-D constant off-grid number", state.offGrid(0, TallyNumber), 1e-6);
    }
    {
        const double t = 0.4;
        PopulationState state = exponentialStart(grid, 0.25);
        const Moments3 m0 = moments(grid, state);
        const SumKernel kernel(grid, 1.0);
        Model model;
        model.add(std::make_unique<Aggregation>(grid, 1, kernel));
        solve(model, state, 0.0, t, dormandPrince(1e-7));
        const Moments3 m = moments(grid, state);
        check.relative("3-D total-volume sum kernel M0", m.m000 + state.offGrid(0, TallyNumber), m0.m000 * std::exp(-m0.vol1 * t), 1e-6);
        check.relative("3-D total-volume sum kernel M2(V)", m.vol2, m0.vol2 * std::exp(2 * m0.vol1 * t), 0.10);
        check.atMost("3-D sum kernel off-grid number", state.offGrid(0, TallyNumber), 1e-6);
    }
    return check.exitCode();
}
