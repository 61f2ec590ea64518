#pragma once
// Phase densities (Table 6.5) and the derived granule properties of pbm.md 1.

namespace pbm {

struct Material {
    double solidDensity = 512.0;   // kg/m3
    double liquidDensity = 1000.0; // kg/m3
    double gasDensity = 1.225;     // kg/m3

    double mass(double s, double l, double g) const { return solidDensity * s + liquidDensity * l + gasDensity * g; }
    // Liquid content on a mass basis, LC = rho_l l / (rho_s s).
    double liquidContent(double s, double l) const { return liquidDensity * l / (solidDensity * s); }
};

inline double porosity(double s, double l, double g) { return (l + g) / (s + l + g); }

} // namespace pbm
