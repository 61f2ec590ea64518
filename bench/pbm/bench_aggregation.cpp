// One aggregation evaluation on the dissertation's 8 x 8 x 8 grid (512 bins,
// one compartment, mechanistic kernel with every bin populated): the
// precomputed pair table against the naive double loop that evaluates the
// kernel and finds the aggregate's cell for every ordered pair. Both give the
// same rates (checked); their costs are measured in the same run.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <algorithm>
#include <utility>
#include <random>

#include "mechanisms/aggregation/Aggregation.hpp"
#include "mechanisms/aggregation/MechanisticKernel.hpp"
#include "redistribution/CellAverage.hpp"

using namespace pbm;

namespace {

// The textbook form: for every ordered pair, the kernel, the aggregate's cell
// and half the events (each unordered pair is met twice).
void naiveRate(const Grid& grid, const AggregationKernel& kernel, const PopulationState& state, PopulationState& rate,
               CellAverageBirths& births)
{
    const auto n = state.number(0);
    auto r = rate.number(0);
    births.clear();
    for (int a = 0; a < grid.binCount(); ++a) {
        for (int b = 0; b < grid.binCount(); ++b) {
            const double events = kernel.value(0, a, b) * n[a] * n[b];
            r[a] -= events;
            const double s = grid.solid(a) + grid.solid(b), l = grid.liquid(a) + grid.liquid(b), g = grid.gas(a) + grid.gas(b);
            const int i = grid.axis(Solid).cellOf(s), j = grid.axis(Liquid).cellOf(l), k = grid.axis(Gas).cellOf(g);
            const int cell = i < 0 || j < 0 || k < 0 ? births.beyondGrid() : grid.index(i, j, k);
            births.add(cell, 0.5 * events, 0.5 * events * s, 0.5 * events * l, 0.5 * events * g);
        }
    }
    births.placeInto(rate, 0);
}

double cpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Wall and processor time per call, in ms, of `calls` calls.
template <class F>
std::pair<double, double> millisecondsPerCall(F f, int calls)
{
    const auto start = std::chrono::steady_clock::now();
    const double cpuStart = cpuSeconds();
    for (int i = 0; i < calls; ++i) f();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return {1e3 * wall / calls, 1e3 * (cpuSeconds() - cpuStart) / calls};
}

} // namespace

int main()
{
    const Grid grid(Axis::geometric(1.92e-13, 2.9, 8), Axis::geometric(7.66e-15, 5.0, 8), Axis::geometric(1.92e-15, 4.5, 8));
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.5, 1.5), exponent(0.0, 10.0);
    AggregationCollisionData data;
    data.pairFrequency = Eigen::MatrixXd::NullaryExpr(8, 8, [&]() { return 1e-3 * u(rng); });
    data.pairFrequency = 0.5 * (data.pairFrequency + data.pairFrequency.transpose()).eval();
    data.meanSpeed = Eigen::VectorXd::Constant(8, 0.5);
    data.correction = 1.0;
    // LC_min = 0 makes every pair aggregate: the full 131 328-pair table.
    const MechanisticKernel kernel(grid, Material{}, 8.5, 0.0, {data});
    PopulationState state(grid.binCount(), 1);
    for (int b = 0; b < grid.binCount(); ++b) state.number(0)[b] = std::pow(10.0, exponent(rng));

    const Aggregation table(grid, 1, kernel);
    std::pair<double, double> buildMs{1e9, 1e9};
    for (int round = 0; round < 3; ++round) {
        const auto b = millisecondsPerCall([&] { const Aggregation again(grid, 1, kernel); }, 1);
        buildMs = {std::min(buildMs.first, b.first), std::min(buildMs.second, b.second)};
    }

    PopulationState tableRate(grid.binCount(), 1), naive(grid.binCount(), 1);
    CellAverageBirths births(grid);
    // The machine is shared: the two methods are timed in alternating rounds
    // and each keeps its fastest round (the one least disturbed by others).
    std::pair<double, double> tableMs{1e9, 1e9}, naiveMs{1e9, 1e9};
    for (int round = 0; round < 20; ++round) {
        const auto t = millisecondsPerCall([&] { tableRate.setZero(); table.addRate(state, tableRate); }, 200);
        const auto n = millisecondsPerCall([&] { naive.setZero(); naiveRate(grid, kernel, state, naive, births); }, 10);
        tableMs = {std::min(tableMs.first, t.first), std::min(tableMs.second, t.second)};
        naiveMs = {std::min(naiveMs.first, n.first), std::min(naiveMs.second, n.second)};
    }
    const double difference = (tableRate.values() - naive.values()).cwiseAbs().maxCoeff() / naive.values().cwiseAbs().maxCoeff();

    std::printf("aggregation, 512 bins, one compartment, %zu ordered pairs in %zu groups of equal destination\n", table.pairCount(0), table.groupCount(0));
    std::printf("  fastest of 20 alternating rounds (200 and 10 calls each; building: of 3):\n");
    std::printf("                                 wall ms   cpu ms\n");
    std::printf("  building the pair table:      %8.3f %8.3f   (once per schedule update)\n", buildMs.first, buildMs.second);
    std::printf("  pair table, one evaluation:   %8.3f %8.3f   (target <= 0.25 ms)\n", tableMs.first, tableMs.second);
    std::printf("  naive double loop, one eval.: %8.3f %8.3f\n", naiveMs.first, naiveMs.second);
    std::printf("  ratio naive / table:          %8.1f %8.1f x\n", naiveMs.first / tableMs.first, naiveMs.second / tableMs.second);
    std::printf("  largest difference of rates:  %8.1e (relative to the largest rate)\n", difference);
    return difference < 1e-12 ? 0 : 1;
}
