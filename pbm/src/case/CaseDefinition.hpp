#pragma once
// Everything a population balance case says, read from an OpenFOAM-style case
// directory:
//   constant/populationBalanceProperties  grid, phases, compartments, initial
//                                          state, mechanisms and parameters
//   constant/recipe                        the batch recipe
//   constant/mechanisticSchedule           CFD-DEM summaries and the air flow rule
//                                          (only when a mechanism needs them)
//   system/controlDict                     integrator and output
// readCase() validates all of it before anything runs; errors are InputError,
// naming the file and the key.
#include <optional>
#include <string>
#include <vector>

#include "case/Schedule.hpp"
#include "grid/Grid.hpp"
#include "mechanisms/liquid_addition/LiquidAddition.hpp"
#include "physics/Material.hpp"

namespace pbm {

struct Recipe {
    double sprayRate = 0;           // g/min of binder solution
    double totalSolution = 0;       // g
    double atomisationPressure = 0; // bar
    double disintegrant = 0;        // % w/w
    double inletTemperature = 0;    // K
};

struct AggregationSettings {
    std::string kernel;            // constant, sum, product, mechanistic
    double beta = 0;               // constant/sum/product coefficient
    double beta0 = 0;              // mechanistic
    double minLiquidContent = 0;   // LC_min, mass basis
    // mechanistic: where E_c comes from. granule: eq 6.29 with the granules'
    // masses (from the class mean speeds, or a specific energy); measured: the
    // CFD-DEM's mean collision energy of the class pair (J), as measured.
    std::string collisionEnergy = "granule";
    // mechanistic: the compartment's number of granules that turns the
    // schedule's omega into C_P1 = omega / N (physics/CollisionScaling.hpp).
    // current: at each schedule update (each granule keeps the DEM's
    // collision rate however few granules are left); initial: at the start,
    // the population the CFD-DEM bed stands for (per pair of particles in a
    // bed of fixed volume the frequency does not depend on their number).
    std::string pairFrequencyCount = "current";
};

struct BreakageSettings {
    std::string selection; // volume, mechanistic
    double rate = 0;       // S1 of S = S1 V (volume)
    double beta1 = 0;      // mechanistic
    std::string collisionEnergy = "granule"; // mechanistic: as AggregationSettings
};

struct ConsolidationSettings {
    double rate = 0, minPorosity = 0;
};

struct CorrectionSettings {
    bool fromEquation = true; // eq 6.33; otherwise a constant
    double value = 1.0;
};

struct InitialBin {
    int compartment, i, j, k;
    double number;
};

struct IntegratorSettings {
    std::string method = "dormandPrince54";
    double relTol = 1e-4, cflFraction = 0.1, minStep = 1e-9;
    double splitStep = 0; // s; > 0: Strang splitting of events and transport
    double absTol = 0;    // granules per bin; 0: relTol * 1e-6 * the largest initial bin
};

struct CaseDefinition {
    std::string directory;
    std::vector<std::string> compartments;
    std::vector<SprayTarget> spray;
    std::optional<Grid> grid;
    Material material;
    std::vector<InitialBin> initial;
    std::optional<AggregationSettings> aggregation;
    std::optional<BreakageSettings> breakage;
    std::optional<SprayDistribution> liquidAddition;
    std::optional<ConsolidationSettings> consolidation;
    bool transfer = false;
    CorrectionSettings correction;
    Recipe recipe;
    std::optional<Schedule> schedule;
    std::string scheduleDescription;
    IntegratorSettings integrator;
    double writeInterval = 50; // g of solution between output rows
    std::string outputName = "populationBalance";

    // Mechanistic aggregation or breakage: collision data and theta_cf needed.
    bool usesMechanisticRates() const;
    bool needsSchedule() const;
};

CaseDefinition readCase(const std::string& directory);

// theta_cf of eq 6.33 for the case's recipe and one compartment's conditions.
double correctionCoefficient(const Recipe& recipe, const CompartmentConditions& conditions);

// File names relative to the case, as errors quote them.
namespace caseFiles {
inline const char* properties = "constant/populationBalanceProperties";
inline const char* recipe = "constant/recipe";
inline const char* schedule = "constant/mechanisticSchedule";
inline const char* control = "system/controlDict";
} // namespace caseFiles

} // namespace pbm
