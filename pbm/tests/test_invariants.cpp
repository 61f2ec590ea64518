// Conservation laws and structural properties, on the dissertation's
// 8 x 8 x 8 grid with two compartments and random (log-uniform) densities.
//
// - aggregation, breakage, transfer: d/dt of total s, l, g (on + off grid)
//   is zero to 1e-12 relative to the gross rates; transfer keeps the number;
// - aggregation: births equal half the deaths in number for every
//   evaluation (deaths from an independent double loop over the kernel), to
//   1e-12; the mechanistic kernel is symmetric (exactly), with energies from
//   mean speeds (compartment 1) and from a specific collision energy
//   (compartment 2, E_c = m_hat e to 1e-12);
// - all mechanisms together over 600 s (Dormand-Prince): total s conserved to
//   1e-12, total liquid = initial + spray rate * t to 1e-12;
// - liquid addition: shares per granule equal (as printed) or proportional to
//   d^2 (1e-12), adding up to the spray rate (1e-12), only in the spray
//   compartment;
// - consolidation: each granule's porosity follows d(eps)/dt =
//   -beta_con (eps - eps_min) to 1e-12, s and l do not change, and a
//   population on a fine gas grid follows eps_min + (eps0 - eps_min)
//   exp(-beta_con t) within 1 %;
// - granules pushed past the end of a small grid are tallied, with totals
//   (on + off grid) conserved to 1e-12.
#include <random>

#include "integrators/EmbeddedRungeKutta.hpp"
#include "mechanisms/aggregation/Aggregation.hpp"
#include "mechanisms/aggregation/AnalyticKernels.hpp"
#include "mechanisms/aggregation/MechanisticKernel.hpp"
#include "mechanisms/breakage/Breakage.hpp"
#include "mechanisms/consolidation/Consolidation.hpp"
#include "mechanisms/liquid_addition/LiquidAddition.hpp"
#include "mechanisms/transfer/Transfer.hpp"
#include "support/Check.hpp"
#include "support/Runs.hpp"

using namespace pbm;
using namespace pbmtest;

namespace {

Grid dissertationGrid()
{
    return Grid(Axis::geometric(1.92e-13, 2.9, 8), Axis::geometric(7.66e-15, 5.0, 8), Axis::geometric(1.92e-15, 4.5, 8));
}

PopulationState randomState(const Grid& grid, int compartments, std::mt19937& rng)
{
    std::uniform_real_distribution<double> exponent(0.0, 10.0);
    PopulationState state(grid.binCount(), compartments);
    for (int c = 0; c < compartments; ++c)
        for (int b = 0; b < grid.binCount(); ++b) state.number(c)[b] = std::pow(10.0, exponent(rng));
    return state;
}

// Net rate of each conserved quantity and the gross rate it is measured against.
struct Balance {
    double net[4] = {0, 0, 0, 0}, gross[4] = {0, 0, 0, 0};
};

Balance balance(const Grid& grid, const PopulationState& rate)
{
    Balance out;
    for (int c = 0; c < rate.compartmentCount(); ++c) {
        for (int b = 0; b < grid.binCount(); ++b) {
            const double r = rate.number(c)[b];
            const double x[4] = {1.0, grid.solid(b), grid.liquid(b), grid.gas(b)};
            for (int q = 0; q < 4; ++q) { out.net[q] += r * x[q]; out.gross[q] += std::abs(r) * x[q]; }
        }
        for (int q = 0; q < 4; ++q) {
            out.net[q] += rate.offGrid(c, TallyEntry(q));
            out.gross[q] += std::abs(rate.offGrid(c, TallyEntry(q)));
        }
    }
    return out;
}

void checkConserved(Checks& check, const std::string& mechanism, const Grid& grid, const Mechanism& m,
                    const PopulationState& state, bool number)
{
    PopulationState rate(state.binCount(), state.compartmentCount());
    rate.setZero();
    m.addRate(state, rate);
    const Balance b = balance(grid, rate);
    const char* names[4] = {"number", "solid", "liquid", "gas"};
    for (int q = number ? 0 : 1; q < 4; ++q)
        check.atMost(mechanism + ": net/gross rate of " + names[q], std::abs(b.net[q]) / b.gross[q], 1e-12);
}

std::vector<AggregationCollisionData> collisionData(int compartments, std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(0.1, 1.0);
    std::vector<AggregationCollisionData> out;
    for (int c = 0; c < compartments; ++c) {
        AggregationCollisionData d;
        d.pairFrequency.resize(8, 8);
        for (int i = 0; i < 8; ++i)
            for (int j = 0; j <= i; ++j) d.pairFrequency(i, j) = d.pairFrequency(j, i) = 1e-8 * u(rng);
        d.meanSpeed = Eigen::VectorXd::NullaryExpr(8, [&]() { return u(rng); });
        d.correction = u(rng);
        if (c == 1) { // the second compartment takes its energies from a specific collision energy
            d.specificEnergy.resize(8, 8);
            for (int i = 0; i < 8; ++i)
                for (int j = 0; j <= i; ++j) d.specificEnergy(i, j) = d.specificEnergy(j, i) = 0.5 * u(rng);
        }
        out.push_back(d);
    }
    return out;
}

std::vector<BreakageCollisionData> breakageData(int compartments, std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(0.1, 1.0);
    std::vector<BreakageCollisionData> out;
    for (int c = 0; c < compartments; ++c)
        out.push_back({Eigen::VectorXd::NullaryExpr(8, [&]() { return 100 * u(rng); }),
                       Eigen::VectorXd::NullaryExpr(8, [&]() { return u(rng); }), u(rng)});
    return out;
}

std::vector<std::vector<Eigen::VectorXd>> transferRates(std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(0.0, 2.0);
    std::vector<std::vector<Eigen::VectorXd>> rates(2, std::vector<Eigen::VectorXd>(2, Eigen::VectorXd::Zero(8)));
    rates[0][1] = Eigen::VectorXd::NullaryExpr(8, [&]() { return u(rng); });
    rates[1][0] = Eigen::VectorXd::NullaryExpr(8, [&]() { return u(rng); });
    return rates;
}

} // namespace

int main()
{
    Checks check;
    std::mt19937 rng(2024);
    const Grid grid = dissertationGrid();
    const Material material;

    // Rate-level conservation and birth/death balance on random states.
    const MechanisticKernel kernel(grid, material, 8.5, 0.08, collisionData(2, rng));
    const Aggregation aggregation(grid, 2, kernel);
    const MechanisticSelection selection(grid, material, 1e6, breakageData(2, rng));
    const Breakage breakage(grid, 2, selection);
    const Transfer transfer(grid, transferRates(rng));
    for (int trial = 0; trial < 3; ++trial) {
        const PopulationState state = randomState(grid, 2, rng);
        const std::string tag = " (state " + std::to_string(trial + 1) + ")";
        checkConserved(check, "aggregation" + tag, grid, aggregation, state, false);
        checkConserved(check, "breakage" + tag, grid, breakage, state, false);
        checkConserved(check, "transfer" + tag, grid, transfer, state, true);

        PopulationState rate(grid.binCount(), 2);
        rate.setZero();
        aggregation.addRate(state, rate);
        double deaths = 0.0, net = 0.0;
        for (int c = 0; c < 2; ++c) {
            for (int a = 0; a < grid.binCount(); ++a)
                for (int b = 0; b < grid.binCount(); ++b)
                    deaths += kernel.value(c, a, b) * state.number(c)[a] * state.number(c)[b];
            net += rate.number(c).sum() + rate.offGrid(c, TallyNumber);
        }
        const double births = net + deaths;
        check.relative("aggregation births = deaths/2" + tag, births, 0.5 * deaths, 1e-12);
    }
    double asymmetry = 0.0;
    for (int c = 0; c < 2; ++c)
        for (int a = 0; a < grid.binCount(); ++a)
            for (int b = 0; b < a; ++b)
                asymmetry = std::max(asymmetry, std::abs(kernel.value(c, a, b) - kernel.value(c, b, a)) /
                                                    std::max(1e-300, std::abs(kernel.value(c, a, b))));
    check.atMost("mechanistic kernel asymmetry beta(a,b) vs beta(b,a)", asymmetry, 0.0);
    {
        // With a specific collision energy e (J/kg), E_c = m_hat e for the
        // population's own granule masses.
        const int a = grid.index(2, 3, 1), b = grid.index(5, 1, 4);
        const double ma = material.mass(grid.solid(a), grid.liquid(a), grid.gas(a));
        const double mb = material.mass(grid.solid(b), grid.liquid(b), grid.gas(b));
        std::mt19937 again(2024);
        const auto data = collisionData(2, again);
        check.relative("collision energy = reduced mass * specific energy", kernel.collisionEnergy(1, a, b),
                       ma * mb / (ma + mb) * data[1].specificEnergy(2, 5), 1e-12);
    }

    // All mechanisms over time: the spray adds liquid, nothing else creates or
    // destroys any phase. Once with everything explicit (Dormand-Prince), once
    // additive (kennedyCarpenter32) with the transfer solved implicitly.
    for (const bool additive : {false, true}) {
        const std::string tag = additive ? "all mechanisms, transfer implicit" : "all mechanisms";
        PopulationState state(grid.binCount(), 2);
        state.number(0)[0] = 1e9;
        state.number(1)[0] = 1e9;
        const double sprayRate = 8.0 / 60.0 * 1e-3 / 1000.0; // 8 g/min of liquid, m3/s
        Model model;
        model.add(std::make_unique<Aggregation>(grid, 2, kernel));
        model.add(std::make_unique<Breakage>(grid, 2, selection));
        const Transfer transfer(grid, transferRates(rng));
        if (!additive) model.add(std::make_unique<Transfer>(transfer));
        model.add(std::make_unique<LiquidAddition>(grid, sprayRate, SprayDistribution::SurfaceArea,
                                                   std::vector<SprayTarget>{{0, 1.0}}));
        model.add(std::make_unique<Consolidation>(grid, 2, 1e-9, 0.03));
        const Totals before = inventory(grid, state);
        const double t = 600.0;
        StepReport report;
        if (additive) {
            EmbeddedRungeKuttaSettings settings;
            settings.relTol = 1e-6;
            const RateFunction rest = [&model](const PopulationState& y, PopulationState& r) { model.rate(y, r); };
            report = EmbeddedRungeKutta(kennedyCarpenter32(), settings).advance(state, 0.0, t, rest, transfer);
        } else {
            report = solve(model, state, 0.0, t, dormandPrince(1e-6));
        }
        std::printf("%s: %ld steps, %ld rejected, step %.3g..%.3g s\n", tag.c_str(), report.steps, report.rejected,
                    report.smallestStep, report.largestStep);
        const Totals after = inventory(grid, state);
        check.relative(tag + ": total solid conserved", after.solid, before.solid, 1e-12);
        check.relative(tag + ": liquid = initial + spray * t", after.liquid, before.liquid + sprayRate * t, 1e-12);
        check.atLeast(tag + ": liquid sprayed / initial liquid (the check has something to check)", sprayRate * t / before.liquid, 4.0);
    }

    // Liquid addition (eq 6.39): every granule gets the same share, or a share
    // proportional to d^2, and the shares add up to the spray rate.
    for (const SprayDistribution how : {SprayDistribution::PerParticle, SprayDistribution::SurfaceArea}) {
        const std::string tag = how == SprayDistribution::PerParticle ? "per particle" : "surface area";
        const int a = grid.index(0, 0, 2), b = grid.index(5, 0, 1);
        PopulationState state(grid.binCount(), 2);
        state.number(0)[a] = 3e9;
        state.number(0)[b] = 2e8;
        const double u = 1e-7;
        const LiquidAddition spray(grid, u, how, {{0, 1.0}});
        PopulationState rate(grid.binCount(), 2);
        rate.setZero();
        spray.addRate(state, rate);
        const double dl = grid.axis(Liquid).pivot(1) - grid.axis(Liquid).pivot(0);
        const double ga = -rate.number(0)[a] * dl / state.number(0)[a], gb = -rate.number(0)[b] * dl / state.number(0)[b];
        const double ratio = how == SprayDistribution::PerParticle ? 1.0 : std::pow(grid.diameter(b) / grid.diameter(a), 2);
        check.relative("liquid addition " + tag + ": dl/dt ratio of two bins", gb / ga, ratio, 1e-12);
        check.relative("liquid addition " + tag + ": shares add up to the spray rate",
                       state.number(0)[a] * ga + state.number(0)[b] * gb, u, 1e-12);
        check.atMost("liquid addition " + tag + ": nothing for the compartment without spray",
                     rate.number(1).cwiseAbs().sum(), 0.0);
    }

    // Consolidation.
    {
        const double beta = 0.5, epsMin = 0.03;
        double worst = 0.0;
        for (double s : {1e-12, 3e-12}) for (double l : {1e-13, 5e-13}) for (double g : {2e-13, 8e-13}) {
            const double V = s + l + g, eps = (l + g) / V;
            const double depsdt = s / (V * V) * Consolidation::gasRate(s, l, g, beta, epsMin);
            worst = std::max(worst, std::abs(depsdt + beta * (eps - epsMin)) / (beta * (eps - epsMin)));
        }
        check.atMost("consolidation: d(eps)/dt = -beta (eps - eps_min), worst relative error", worst, 1e-12);

        const PopulationState state = randomState(grid, 2, rng);
        const Consolidation consolidation(grid, 2, 1e-3, epsMin);
        PopulationState rate(grid.binCount(), 2);
        rate.setZero();
        consolidation.addRate(state, rate);
        const Balance b = balance(grid, rate);
        check.atMost("consolidation: net/gross rate of number", std::abs(b.net[0]) / b.gross[0], 1e-12);
        check.atMost("consolidation: net/gross rate of solid", std::abs(b.net[1]) / b.gross[1], 1e-12);
        check.atMost("consolidation: net/gross rate of liquid", std::abs(b.net[2]) / b.gross[2], 1e-12);
        double expected = 0.0;
        for (int c = 0; c < 2; ++c)
            for (int bin = 0; bin < grid.binCount(); ++bin)
                if (grid.indices(bin)[Gas] > 0)
                    expected += state.number(c)[bin] * Consolidation::gasRate(grid.solid(bin), grid.liquid(bin), grid.gas(bin), 1e-3, epsMin);
        check.relative("consolidation: gas rate = sum N dg/dt above the gas floor", b.net[3], expected, 1e-12);

        // One solid and liquid size, a fine gas grid: porosity decays exponentially.
        const double s = 1.0, l = 0.1, g0 = 0.9;
        const Grid fine(Axis::uniform(s, 1.0, 1), Axis::uniform(l, 1.0, 1), Axis::uniform(0.001, 0.001, 1000));
        PopulationState pop(fine.binCount(), 1);
        pop.number(0)[fine.axis(Gas).cellOf(g0)] = 1.0;
        Model model;
        model.add(std::make_unique<Consolidation>(fine, 1, beta, epsMin));
        const double eps0 = (l + fine.axis(Gas).pivot(fine.axis(Gas).cellOf(g0))) / (s + l + fine.axis(Gas).pivot(fine.axis(Gas).cellOf(g0)));
        EmbeddedRungeKuttaSettings settings;
        settings.relTol = 1e-6;
        const double t = 2.0;
        solve(model, pop, 0.0, t, EmbeddedRungeKutta(bogackiShampine32(), settings));
        double n = 0, meanEps = 0;
        for (int bin = 0; bin < fine.binCount(); ++bin) {
            n += pop.number(0)[bin];
            meanEps += pop.number(0)[bin] * (l + fine.gas(bin)) / fine.volume(bin);
        }
        check.relative("consolidation: mean porosity after 2 s", meanEps / n, epsMin + (eps0 - epsMin) * std::exp(-beta * t), 0.01);
    }

    // Off the end of a small grid.
    {
        const Grid small(Axis::geometric(1.0, 2.0, 3), Axis::geometric(0.1, 2.0, 3), Axis::geometric(0.1, 2.0, 3));
        PopulationState state(small.binCount(), 1);
        state.number(0)[0] = 1.0;
        const ConstantKernel constant(1.0);
        Model model;
        model.add(std::make_unique<Aggregation>(small, 1, constant));
        const Totals before = inventory(small, state);
        solve(model, state, 0.0, 20.0, dormandPrince(1e-8));
        const Totals after = inventory(small, state);
        check.atLeast("small grid: solid volume tallied off the grid (fraction)", state.offGrid(0, TallySolid) / before.solid, 0.1);
        check.relative("small grid: solid on + off grid conserved", after.solid, before.solid, 1e-12);
        check.relative("small grid: liquid on + off grid conserved", after.liquid, before.liquid, 1e-12);
        check.relative("small grid: gas on + off grid conserved", after.gas, before.gas, 1e-12);
    }
    return check.exitCode();
}
