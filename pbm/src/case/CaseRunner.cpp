#include "case/CaseRunner.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>

#include "case/Dictionary.hpp"
#include "integrators/EmbeddedRungeKutta.hpp"
#include "integrators/ExplicitEuler.hpp"
#include "integrators/StrangSplitting.hpp"
#include "mechanisms/aggregation/Aggregation.hpp"
#include "mechanisms/aggregation/AnalyticKernels.hpp"
#include "mechanisms/aggregation/MechanisticKernel.hpp"
#include "mechanisms/breakage/Breakage.hpp"
#include "mechanisms/consolidation/Consolidation.hpp"
#include "mechanisms/transfer/Transfer.hpp"
#include "physics/CollisionScaling.hpp"
#include "physics/CorrectionCoefficient.hpp"

namespace pbm {

PopulationState initialState(const CaseDefinition& c)
{
    PopulationState state(c.grid->binCount(), static_cast<int>(c.compartments.size()));
    for (const InitialBin& b : c.initial) state.number(b.compartment)[c.grid->index(b.i, b.j, b.k)] += b.number;
    return state;
}

double liquidVolumeRate(const CaseDefinition& c)
{
    // The whole binder solution counts as liquid (its 6 % binder is not added
    // to the solid): g/min -> kg/s -> m3/s.
    return c.recipe.sprayRate / 60.0 / 1000.0 / c.material.liquidDensity;
}

namespace {

double correctionFor(const CaseDefinition& c, const CompartmentConditions& k, const std::string& compartment)
{
    if (!c.correction.fromEquation) return c.correction.value;
    const double theta = correctionCoefficient(c.recipe, k);
    if (!(theta > 0.0))
        throw InputError(caseFiles::schedule, compartment + "/sprayResidenceTime", 0,
                         "theta_cf of eq 6.33 is " + std::to_string(theta)
                             + " <= 0 for the conditions interpolated between the schedule's points");
    return theta;
}

} // namespace

void CaseModel::rate(const PopulationState& state, PopulationState& rate) const
{
    events.rate(state, rate);
    for (const auto& m : transport.mechanisms()) m->addRate(state, rate);
}

void CaseModel::explicitRate(const PopulationState& state, PopulationState& rate) const
{
    rate.setZero();
    for (const auto& m : events.mechanisms()) {
        if (m.get() == breakage) breakage->addBirthRate(state, rate);
        else m->addRate(state, rate);
    }
    for (const auto& m : transport.mechanisms())
        if (m.get() != transfer) m->addRate(state, rate);
}

std::vector<std::string> CaseModel::mechanismNames() const
{
    std::vector<std::string> names;
    for (const Model* m : {&events, &transport})
        for (const auto& mechanism : m->mechanisms()) names.push_back(mechanism->name());
    return names;
}

CaseModel buildModel(const CaseDefinition& c, const std::vector<CompartmentConditions>* conditions, const PopulationState& state,
                     const PopulationState& initial)
{
    const Grid& grid = *c.grid;
    const int compartments = static_cast<int>(c.compartments.size());
    CaseModel model;
    if (c.aggregation) {
        const AggregationSettings& a = *c.aggregation;
        std::unique_ptr<AggregationKernel> kernel;
        if (a.kernel == "constant") kernel = std::make_unique<ConstantKernel>(a.beta);
        else if (a.kernel == "sum") kernel = std::make_unique<SumKernel>(grid, a.beta);
        else if (a.kernel == "product") kernel = std::make_unique<ProductKernel>(grid, a.beta);
        else {
            std::vector<AggregationCollisionData> data;
            for (int i = 0; i < compartments; ++i) {
                const CompartmentConditions& k = (*conditions)[i];
                const double n = (a.pairFrequencyCount == "initial" ? initial : state).number(i).sum();
                if (a.pairFrequencyCount == "initial" && !(n > 0.0))
                    throw InputError(caseFiles::properties, "aggregation/pairFrequencyCount", 0,
                                     "initial: compartment " + c.compartments[i] + " has no granules at the start");
                data.push_back({n > 0.0 ? pairCollisionFrequency(k.collisionFrequency, n)
                                        : Eigen::MatrixXd::Zero(k.collisionFrequency.rows(), k.collisionFrequency.cols()),
                                k.meanSpeed, correctionFor(c, k, c.compartments[i]), k.collisionEnergy,
                                a.collisionEnergy == "measured" ? k.measuredCollisionEnergy : Eigen::MatrixXd()});
            }
            kernel = std::make_unique<MechanisticKernel>(grid, c.material, a.beta0, a.minLiquidContent, std::move(data));
        }
        model.events.add(std::make_unique<Aggregation>(grid, compartments, *kernel));
    }
    if (c.breakage) {
        std::unique_ptr<BreakageSelection> selection;
        if (c.breakage->selection == "volume") {
            selection = std::make_unique<VolumeSelection>(grid, c.breakage->rate);
        } else {
            std::vector<BreakageCollisionData> data;
            for (int i = 0; i < compartments; ++i) {
                const CompartmentConditions& k = (*conditions)[i];
                data.push_back({k.collisionRate, k.meanSpeed, correctionFor(c, k, c.compartments[i]),
                                k.collisionEnergy.size() > 0 ? Eigen::VectorXd(k.collisionEnergy.diagonal()) : Eigen::VectorXd(),
                                c.breakage->collisionEnergy == "measured"
                                    ? Eigen::VectorXd(k.measuredCollisionEnergy.diagonal()) : Eigen::VectorXd()});
            }
            selection = std::make_unique<MechanisticSelection>(grid, c.material, c.breakage->beta1, std::move(data));
        }
        auto breakage = std::make_unique<Breakage>(grid, compartments, *selection);
        model.breakage = breakage.get();
        model.events.add(std::move(breakage));
    }
    if (c.liquidAddition) model.transport.add(std::make_unique<LiquidAddition>(grid, liquidVolumeRate(c), *c.liquidAddition, c.spray));
    if (c.consolidation)
        model.transport.add(std::make_unique<Consolidation>(grid, compartments, c.consolidation->rate, c.consolidation->minPorosity));
    if (c.transfer && compartments > 1) {
        std::vector<std::vector<Eigen::VectorXd>> rates;
        for (int i = 0; i < compartments; ++i) rates.push_back((*conditions)[i].transferRate);
        auto transfer = std::make_unique<Transfer>(grid, rates);
        model.transfer = transfer.get();
        model.transport.add(std::move(transfer));
    }
    if (model.transfer || model.breakage) {
        std::vector<Eigen::VectorXd> losses;
        for (int i = 0; model.breakage && i < compartments; ++i) losses.push_back(model.breakage->lossRate(i));
        model.linear = std::make_unique<LinearPart>(grid, compartments, model.transfer, std::move(losses));
    }
    return model;
}

std::unique_ptr<Integrator> makeIntegrator(const IntegratorSettings& s, double absTol)
{
    if (s.method == "explicitEuler") {
        ExplicitEulerSettings e;
        e.cflFraction = s.cflFraction;
        e.minStep = s.minStep;
        return std::make_unique<ExplicitEuler>(e);
    }
    EmbeddedRungeKuttaSettings r;
    r.relTol = s.relTol;
    r.absTol = s.absTol > 0.0 ? s.absTol : absTol;
    r.minStep = s.minStep;
    return std::make_unique<EmbeddedRungeKutta>(s.method == "bogackiShampine32"    ? bogackiShampine32()
                                                : s.method == "kennedyCarpenter32" ? kennedyCarpenter32()
                                                                                   : dormandPrince54(),
                                                r);
}

namespace {

OutputRow snapshot(const CaseDefinition& c, const PopulationState& state, double time, double sprayed, double airFlow)
{
    OutputRow row;
    row.time = time;
    row.sprayed = sprayed;
    row.airFlow = airFlow;
    Eigen::VectorXd all = Eigen::VectorXd::Zero(state.binCount());
    for (int i = 0; i < state.compartmentCount(); ++i) {
        const Eigen::VectorXd n = state.number(i);
        row.compartments.push_back(sizeStatistics(*c.grid, c.material, n));
        all += n;
        row.offGrid.push_back({state.offGrid(i, TallyNumber), state.offGrid(i, TallySolid), state.offGrid(i, TallyLiquid),
                               state.offGrid(i, TallyGas)});
    }
    row.overall = sizeStatistics(*c.grid, c.material, all);
    return row;
}

} // namespace

CaseResults runCase(const CaseDefinition& c, std::ostream& log)
{
    CaseResults results;
    PopulationState state = initialState(c);
    // One absolute tolerance for the whole run, from the initial state.
    const std::unique_ptr<Integrator> integrator =
        makeIntegrator(c.integrator, c.integrator.relTol * 1e-6 * state.allNumbers().cwiseAbs().maxCoeff());
    const double gramsPerSecond = c.recipe.sprayRate / 60.0;
    const double total = c.recipe.totalSolution;
    const double update = c.schedule ? c.schedule->rule().updateEvery : total;
    const double eps = 1e-9 * total;
    auto flowAt = [&](double sprayed) { return c.schedule ? c.schedule->rule().flowAt(sprayed) : 0.0; };

    results.rows.push_back(snapshot(c, state, 0.0, 0.0, flowAt(0.0)));
    const PopulationState initial = state;
    double sprayed = 0.0, nextWrite = c.writeInterval;
    double step = 0.0, eventsStep = 0.0, transportStep = 0.0; // carried from one call to the next
    while (sprayed < total - eps) {
        const double segmentEnd = std::min(total, (std::floor((sprayed + eps) / update) + 1.0) * update);
        const double flow = flowAt(sprayed);
        std::vector<CompartmentConditions> conditions;
        if (c.schedule) conditions = c.schedule->interpolate(flow, c.recipe.inletTemperature);
        const CaseModel model = buildModel(c, c.schedule ? &conditions : nullptr, state, initial);
        ++results.scheduleUpdates;
        log << "sprayed " << sprayed << " g: air flow " << flow << " m3/h, mechanisms:";
        for (const auto& name : model.mechanismNames()) log << ' ' << name;
        log << std::endl;
        const RateFunction rate = [&model](const PopulationState& y, PopulationState& r) { model.rate(y, r); };
        const RateFunction events = [&model](const PopulationState& y, PopulationState& r) { model.events.rate(y, r); };
        const RateFunction transport = [&model](const PopulationState& y, PopulationState& r) { model.transport.rate(y, r); };
        while (sprayed < segmentEnd - eps) {
            const double target = std::min(segmentEnd, nextWrite);
            const double t0 = sprayed / gramsPerSecond, t1 = target / gramsPerSecond;
            if (c.integrator.splitStep > 0.0) {
                results.steps.merge(StrangSplitting(*integrator, c.integrator.splitStep)
                                        .advance(state, t0, t1, events, transport, eventsStep, transportStep));
            } else {
                const RateFunction explicitPart = [&model](const PopulationState& y, PopulationState& r) {
                    model.explicitRate(y, r);
                };
                const StepReport r = model.linear ? integrator->advance(state, t0, t1, explicitPart, *model.linear, step)
                                                  : integrator->advance(state, t0, t1, rate, step);
                if (r.nextStep > 0.0) step = r.nextStep;
                results.steps.merge(r);
            }
            sprayed = target;
            if (sprayed >= nextWrite - eps) {
                results.rows.push_back(snapshot(c, state, sprayed / gramsPerSecond, sprayed, flow));
                nextWrite += c.writeInterval;
            }
        }
    }
    if (results.rows.back().sprayed < total - eps)
        results.rows.push_back(snapshot(c, state, total / gramsPerSecond, total, flowAt(total)));
    results.finalState = state;
    return results;
}

} // namespace pbm
