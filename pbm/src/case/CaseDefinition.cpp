#include "case/CaseDefinition.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "case/Dictionary.hpp"
#include "physics/CorrectionCoefficient.hpp"

namespace pbm {

double correctionCoefficient(const Recipe& recipe, const CompartmentConditions& conditions)
{
    return correctionCoefficient(CorrectionInputs{recipe.atomisationPressure, recipe.disintegrant,
                                                  conditions.particleHeatingRate, conditions.sprayResidenceTime,
                                                  recipe.sprayRate});
}

bool CaseDefinition::usesMechanisticRates() const
{
    return (aggregation && aggregation->kernel == "mechanistic") || (breakage && breakage->selection == "mechanistic");
}

bool CaseDefinition::needsSchedule() const { return usesMechanisticRates() || transfer; }

namespace {

Dictionary read(const std::string& directory, const char* relative)
{
    return Dictionary::readFile((std::filesystem::path(directory) / relative).string(), relative);
}

Axis readAxis(const Dictionary& d)
{
    const std::string type = d.word("type");
    if (type == "none") {
        d.allowOnly({"type"});
        return Axis::absent();
    }
    if (type == "geometric") d.allowOnly({"type", "coef", "base", "bins"});
    else if (type == "uniform") d.allowOnly({"type", "first", "step", "bins"});
    else d.fail("type", "unknown axis type '" + type + "' (geometric, uniform or none)");
    const int bins = d.integer("bins");
    if (bins < 1) d.fail("bins", "a grid needs at least one bin, got " + std::to_string(bins));
    if (type == "geometric") {
        const double coef = d.positiveScalar("coef");
        const double base = d.scalar("base");
        if (!(base > 1.0)) d.fail("base", "must be > 1 (a base of 1 gives bins of zero width)");
        return Axis::geometric(coef, base, bins);
    }
    return Axis::uniform(d.positiveScalar("first"), d.positiveScalar("step"), bins);
}

int compartmentIndex(const CaseDefinition& c, const Dictionary& d, const std::string& key, const std::string& name)
{
    const auto it = std::find(c.compartments.begin(), c.compartments.end(), name);
    if (it == c.compartments.end()) d.fail(key, "unknown compartment '" + name + "'");
    return static_cast<int>(it - c.compartments.begin());
}

// initial { bins ( (compartment i j k number) ... ); } with bin indices from 1
// as in Table 6.4.
// The source of E_c in a mechanistic kernel or selection (AggregationSettings).
std::string collisionEnergySource(const Dictionary& d)
{
    if (!d.has("collisionEnergy")) return "granule";
    const std::string source = d.word("collisionEnergy");
    if (source != "granule" && source != "measured")
        d.fail("collisionEnergy", "unknown source '" + source + "' (granule or measured)");
    return source;
}

void readInitial(CaseDefinition& c, const Dictionary& d)
{
    d.allowOnly({"bins"});
    const std::vector<Item> rows = d.items("bins");
    if (rows.empty()) d.fail("bins", "the initial state holds no granules");
    const Grid& grid = *c.grid;
    for (const Item& row : rows) {
        if (!row.isList || row.list.size() != 5 || row.list[0].isList)
            d.fail("bins", "each entry must be (compartment i j k number)");
        InitialBin bin;
        bin.compartment = compartmentIndex(c, d, "bins", row.list[0].word);
        int* index[3] = {&bin.i, &bin.j, &bin.k};
        for (int q = 0; q < 3; ++q) {
            const double v = d.itemScalar(row.list[q + 1], "bins");
            const int n = grid.axis(Coordinate(q)).size();
            if (v != std::floor(v) || v < 1 || v > n)
                d.fail("bins", "bin index " + row.list[q + 1].word + " outside 1.." + std::to_string(n));
            *index[q] = static_cast<int>(v) - 1;
        }
        bin.number = d.itemScalar(row.list[4], "bins");
        if (bin.number < 0.0) d.fail("bins", "negative number of granules " + row.list[4].word);
        c.initial.push_back(bin);
    }
}

void readProperties(CaseDefinition& c, const Dictionary& d)
{
    d.allowOnly({"compartments", "sprayCompartments", "grid", "material", "initial", "aggregation", "breakage",
                 "liquidAddition", "consolidation", "transfer", "correction"});
    c.compartments = d.wordList("compartments");
    if (c.compartments.empty()) d.fail("compartments", "needs at least one compartment");
    for (std::size_t i = 0; i < c.compartments.size(); ++i)
        if (std::count(c.compartments.begin(), c.compartments.end(), c.compartments[i]) > 1)
            d.fail("compartments", "'" + c.compartments[i] + "' is named twice");

    const Dictionary& g = d.subDict("grid");
    g.allowOnly({"solid", "liquid", "gas"});
    c.grid.emplace(readAxis(g.subDict("solid")), g.has("liquid") ? readAxis(g.subDict("liquid")) : Axis::absent(),
                   g.has("gas") ? readAxis(g.subDict("gas")) : Axis::absent());
    if (c.grid->axis(Solid).isAbsent()) g.subDict("solid").fail("type", "the solid coordinate cannot be 'none'");

    if (d.has("material")) {
        const Dictionary& m = d.subDict("material");
        m.allowOnly({"solidDensity", "liquidDensity", "gasDensity"});
        c.material.solidDensity = m.positiveScalar("solidDensity");
        c.material.liquidDensity = m.positiveScalar("liquidDensity");
        c.material.gasDensity = m.nonNegativeScalar("gasDensity");
    }

    readInitial(c, d.subDict("initial"));

    if (d.has("aggregation")) {
        const Dictionary& a = d.subDict("aggregation");
        AggregationSettings s;
        s.kernel = a.word("kernel");
        if (s.kernel == "mechanistic") {
            a.allowOnly({"kernel", "beta0", "minLiquidContent", "collisionEnergy", "pairFrequencyCount"});
            s.beta0 = a.nonNegativeScalar("beta0");
            s.minLiquidContent = a.nonNegativeScalar("minLiquidContent");
            s.collisionEnergy = collisionEnergySource(a);
            if (a.has("pairFrequencyCount")) {
                s.pairFrequencyCount = a.word("pairFrequencyCount");
                if (s.pairFrequencyCount != "current" && s.pairFrequencyCount != "initial")
                    a.fail("pairFrequencyCount", "unknown count '" + s.pairFrequencyCount + "' (current or initial)");
            }
        } else if (s.kernel == "constant" || s.kernel == "sum" || s.kernel == "product") {
            a.allowOnly({"kernel", "beta"});
            s.beta = a.nonNegativeScalar("beta");
        } else {
            a.fail("kernel", "unknown kernel '" + s.kernel + "' (constant, sum, product or mechanistic)");
        }
        c.aggregation = s;
    }
    if (d.has("breakage")) {
        const Dictionary& b = d.subDict("breakage");
        BreakageSettings s;
        s.selection = b.word("selection");
        if (s.selection == "mechanistic") {
            b.allowOnly({"selection", "beta1", "collisionEnergy"});
            s.beta1 = b.nonNegativeScalar("beta1");
            s.collisionEnergy = collisionEnergySource(b);
        } else if (s.selection == "volume") {
            b.allowOnly({"selection", "rate"});
            s.rate = b.nonNegativeScalar("rate");
        } else {
            b.fail("selection", "unknown selection '" + s.selection + "' (volume or mechanistic)");
        }
        c.breakage = s;
    }
    if (d.has("liquidAddition")) {
        const Dictionary& l = d.subDict("liquidAddition");
        l.allowOnly({"distribution"});
        const std::string how = l.word("distribution", "perParticle");
        if (how == "perParticle") c.liquidAddition = SprayDistribution::PerParticle;
        else if (how == "surfaceArea") c.liquidAddition = SprayDistribution::SurfaceArea;
        else l.fail("distribution", "unknown distribution '" + how + "' (perParticle or surfaceArea)");
        if (c.grid->axis(Liquid).isAbsent()) l.fail("distribution", "liquid addition needs a liquid coordinate in grid");
        const Dictionary& sp = d.subDict("sprayCompartments");
        double total = 0.0;
        for (const std::string& name : sp.keys()) {
            const double f = sp.positiveScalar(name);
            c.spray.push_back({compartmentIndex(c, sp, name, name), f});
            total += f;
        }
        if (c.spray.empty()) d.fail("sprayCompartments", "names no compartment");
        for (auto& t : c.spray) t.fraction /= total;
    }
    if (d.has("consolidation")) {
        const Dictionary& s = d.subDict("consolidation");
        s.allowOnly({"rate", "minPorosity"});
        ConsolidationSettings cs;
        cs.rate = s.nonNegativeScalar("rate");
        cs.minPorosity = s.nonNegativeScalar("minPorosity");
        if (cs.minPorosity >= 1.0) s.fail("minPorosity", "must be below 1");
        if (c.grid->axis(Gas).isAbsent()) s.fail("rate", "consolidation needs a gas coordinate in grid");
        c.consolidation = cs;
    }
    if (d.has("transfer")) {
        d.subDict("transfer").allowOnly({});
        c.transfer = true;
    }
    if (d.has("correction")) {
        const Dictionary& k = d.subDict("correction");
        const std::string model = k.word("model");
        if (model == "equation6.33") {
            k.allowOnly({"model"});
            c.correction.fromEquation = true;
        } else if (model == "constant") {
            k.allowOnly({"model", "thetaCf"});
            c.correction.fromEquation = false;
            c.correction.value = k.scalar("thetaCf");
            if (!(c.correction.value > 0.0))
                k.fail("thetaCf", "must be positive: theta_cf <= 0 would make aggregation negative and breakage infinite");
        } else {
            k.fail("model", "unknown model '" + model + "' (equation6.33 or constant)");
        }
    }
}

void readRecipe(CaseDefinition& c, const Dictionary& d)
{
    d.allowOnly({"sprayRate", "totalSolution", "atomisationPressure", "disintegrant", "inletTemperature"});
    Recipe& r = c.recipe;
    r.sprayRate = d.positiveScalar("sprayRate");
    r.totalSolution = d.positiveScalar("totalSolution");
    r.atomisationPressure = d.nonNegativeScalar("atomisationPressure");
    r.disintegrant = d.nonNegativeScalar("disintegrant");
    r.inletTemperature = d.positiveScalar("inletTemperature");
}

Eigen::MatrixXd symmetricEnergies(const Dictionary& d, const std::string& key, int classes)
{
    const Eigen::MatrixXd e = d.matrix(key, classes, classes);
    if ((e.array() < 0.0).any()) d.fail(key, "negative energy");
    if (!e.isApprox(e.transpose(), 0.0)) d.fail(key, "must be symmetric (one value per pair of classes)");
    return e;
}

Eigen::VectorXd nonNegativeVector(const Dictionary& d, const std::string& key, int size)
{
    const Eigen::VectorXd v = d.vector(key, size);
    if ((v.array() < 0.0).any()) d.fail(key, "negative rate");
    return v;
}

CompartmentConditions readConditions(const CaseDefinition& c, const Dictionary& d, int self)
{
    const int classes = c.grid->axis(Solid).size();
    const bool mechanisticAggregation = c.aggregation && c.aggregation->kernel == "mechanistic";
    const bool mechanisticBreakage = c.breakage && c.breakage->selection == "mechanistic";
    d.allowOnly({"collisionFrequency", "collisionRate", "meanSpeed", "collisionEnergy", "measuredCollisionEnergy",
                 "transferRate", "sprayResidenceTime", "particleHeatingRate"});
    const bool measured = (mechanisticAggregation && c.aggregation->collisionEnergy == "measured")
                          || (mechanisticBreakage && c.breakage->collisionEnergy == "measured");
    const bool fromGranules = (mechanisticAggregation && c.aggregation->collisionEnergy == "granule")
                              || (mechanisticBreakage && c.breakage->collisionEnergy == "granule");
    CompartmentConditions k;
    if (mechanisticAggregation) {
        k.collisionFrequency = d.matrix("collisionFrequency", classes, classes);
        if ((k.collisionFrequency.array() < 0.0).any()) d.fail("collisionFrequency", "negative rate");
        if (!k.collisionFrequency.isApprox(k.collisionFrequency.transpose(), 0.0))
            d.fail("collisionFrequency", "must be symmetric (collisions are counted once per pair)");
    }
    if (mechanisticBreakage) k.collisionRate = nonNegativeVector(d, "collisionRate", classes);
    if (measured) k.measuredCollisionEnergy = symmetricEnergies(d, "measuredCollisionEnergy", classes);
    if (fromGranules && d.has("collisionEnergy")) k.collisionEnergy = symmetricEnergies(d, "collisionEnergy", classes);
    else if (fromGranules) k.meanSpeed = nonNegativeVector(d, "meanSpeed", classes);
    k.transferRate.assign(c.compartments.size(), Eigen::VectorXd::Zero(classes));
    if (c.transfer && c.compartments.size() > 1) {
        const Dictionary& t = d.subDict("transferRate");
        for (const std::string& to : t.keys()) {
            const int index = compartmentIndex(c, t, to, to);
            if (index == self) t.fail(to, "a compartment cannot transfer to itself");
            k.transferRate[index] = nonNegativeVector(t, to, classes);
        }
    }
    if (c.correction.fromEquation && c.usesMechanisticRates()) {
        k.sprayResidenceTime = d.nonNegativeScalar("sprayResidenceTime");
        k.particleHeatingRate = d.scalar("particleHeatingRate");
    }
    return k;
}

void readSchedule(CaseDefinition& c, const Dictionary& d)
{
    d.allowOnly({"description", "flowRule", "points"});
    c.scheduleDescription = d.word("description", "");
    const Dictionary& f = d.subDict("flowRule");
    f.allowOnly({"initialFlow", "increasePer100g", "minFlow", "maxFlow", "updateEvery"});
    FlowRule rule;
    rule.initialFlow = f.positiveScalar("initialFlow");
    rule.increasePer100g = f.scalar("increasePer100g");
    rule.minFlow = f.positiveScalar("minFlow");
    rule.maxFlow = f.positiveScalar("maxFlow");
    if (rule.maxFlow < rule.minFlow) f.fail("maxFlow", "is below minFlow");
    rule.updateEvery = f.positiveScalar("updateEvery");

    const Dictionary& pts = d.subDict("points");
    std::vector<OperatingPoint> points;
    for (const std::string& name : pts.keys()) {
        const Dictionary& p = pts.subDict(name);
        std::vector<std::string> allowed = {"airFlow", "inletTemperature"};
        allowed.insert(allowed.end(), c.compartments.begin(), c.compartments.end());
        p.allowOnly(allowed);
        OperatingPoint op;
        op.name = name;
        op.airFlow = p.positiveScalar("airFlow");
        op.inletTemperature = p.positiveScalar("inletTemperature");
        for (std::size_t i = 0; i < c.compartments.size(); ++i)
            op.compartments.push_back(readConditions(c, p.subDict(c.compartments[i]), static_cast<int>(i)));
        if (c.correction.fromEquation && c.usesMechanisticRates()) {
            for (std::size_t i = 0; i < c.compartments.size(); ++i) {
                const auto& k = op.compartments[i];
                const double theta = correctionCoefficient(c.recipe, k);
                if (!(theta > 0.0))
                    p.subDict(c.compartments[i]).fail("sprayResidenceTime",
                        "theta_cf of eq 6.33 is " + std::to_string(theta) + " <= 0 with this particleHeatingRate, "
                        "sprayResidenceTime and the recipe's atomisationPressure " + std::to_string(c.recipe.atomisationPressure)
                        + " bar (aggregation would be negative, breakage infinite)");
            }
        }
        points.push_back(std::move(op));
    }
    if (points.empty()) d.fail("points", "no operating points");
    // Interpolation needs the same quantities at every point.
    for (std::size_t i = 0; i < c.compartments.size(); ++i)
        for (const OperatingPoint& op : points)
            if ((op.compartments[i].collisionEnergy.size() > 0) != (points[0].compartments[i].collisionEnergy.size() > 0))
                pts.subDict(op.name).subDict(c.compartments[i]).fail(
                    "collisionEnergy", "given at some operating points and not at others (" + points[0].name + ")");
    c.schedule.emplace(rule, std::move(points));
}

void readControl(CaseDefinition& c, const Dictionary& d)
{
    d.allowOnly({"application", "integrator", "writeInterval", "outputName"});
    const Dictionary& i = d.subDict("integrator");
    i.allowOnly({"method", "relTol", "absTol", "cflFraction", "minStep", "splitStep"});
    IntegratorSettings& s = c.integrator;
    s.method = i.word("method");
    if (s.method != "dormandPrince54" && s.method != "bogackiShampine32" && s.method != "kennedyCarpenter32"
        && s.method != "explicitEuler")
        i.fail("method", "unknown method '" + s.method
                             + "' (kennedyCarpenter32, dormandPrince54, bogackiShampine32 or explicitEuler)");
    if (s.method == "explicitEuler") s.cflFraction = i.has("cflFraction") ? i.positiveScalar("cflFraction") : s.cflFraction;
    else s.relTol = i.has("relTol") ? i.positiveScalar("relTol") : s.relTol;
    if (i.has("minStep")) s.minStep = i.positiveScalar("minStep");
    if (i.has("splitStep")) s.splitStep = i.positiveScalar("splitStep");
    if (i.has("absTol")) s.absTol = i.positiveScalar("absTol");
    c.writeInterval = d.positiveScalar("writeInterval");
    c.outputName = d.word("outputName", c.outputName);
    if (c.outputName.find('/') != std::string::npos || c.outputName.empty() || c.outputName[0] == '.')
        d.fail("outputName", "must be a plain folder name");
}

} // namespace

CaseDefinition readCase(const std::string& directory)
{
    CaseDefinition c;
    c.directory = directory;
    if (!std::filesystem::is_directory(directory)) throw InputError(directory, "", 0, "no such case directory");
    readProperties(c, read(directory, caseFiles::properties));
    readRecipe(c, read(directory, caseFiles::recipe));
    if (c.needsSchedule()) readSchedule(c, read(directory, caseFiles::schedule));
    readControl(c, read(directory, caseFiles::control));
    return c;
}

} // namespace pbm
