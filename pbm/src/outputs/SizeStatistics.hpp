#pragma once
// What a population looks like from outside: moments, volume-based
// percentiles, mean liquid content and porosity, and a sieve analysis.
#include <array>
#include <vector>

#include <Eigen/Dense>

#include "grid/Grid.hpp"
#include "physics/Material.hpp"

namespace pbm {

// The experiments' screens (um) plus a pan (validation.md section 1).
// Each class is [screen, next larger screen); its midpoint is used for d_i.
// The top class, above 590 um, is closed by 850 um, the next screen of the
// same series (US 20 mesh), giving a midpoint of 720 um.
struct SieveSeries {
    std::vector<double> screens = {590, 420, 250, 177, 105, 53}; // um, descending
    double topBound = 850;                                         // um
    int classCount() const { return static_cast<int>(screens.size()) + 1; }
    double lowerBound(int c) const { return c < static_cast<int>(screens.size()) ? screens[c] : 0.0; }
    double upperBound(int c) const { return c == 0 ? topBound : screens[c - 1]; }
    double midpoint(int c) const { return 0.5 * (lowerBound(c) + upperBound(c)); }
    // Class that retains a granule of diameter d (um): the largest screen <= d.
    int classOf(double d) const;
};

struct SizeStatistics {
    double number = 0, solidVolume = 0, liquidVolume = 0, gasVolume = 0;
    double volumeMoment2 = 0;           // sum N V^2, m6
    double d10 = 0, d50 = 0, d90 = 0;   // um, volume-based
    double liquidContent = 0;           // rho_l L / (rho_s S), mass basis
    double porosity = 0;                // (L + G) / (S + L + G)
    double gmd = 0, gsd = 0;            // um, eqs 6.45-6.46 on the sieve classes
    std::vector<double> sieveMassFraction; // per sieve class, largest first
    std::vector<double> sieveNumber;       // granules per sieve class
};

// numbers[b]: granules in bin b (one compartment or a sum of compartments).
SizeStatistics sizeStatistics(const Grid& grid, const Material& material, const Eigen::VectorXd& numbers,
                              const SieveSeries& sieves = {});

// Geometric mean and standard deviation of eqs 6.45-6.46 for masses W_i at
// class diameters d_i.
std::array<double, 2> geometricMeanAndDeviation(const std::vector<double>& mass, const std::vector<double>& diameter);

} // namespace pbm
