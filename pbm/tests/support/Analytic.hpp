#pragma once
// Analytical solutions of validation.md section 4 (x = v/v0, tau = beta0 N0 t)
// and the helpers to compare a sectional solution against them.
#include <cmath>
#include <functional>

#include "grid/Axis.hpp"

namespace pbmtest {

using Density = std::function<double(double v)>;

// Number in [a, b] of a density, by 16-point Gauss-Legendre on sub-intervals.
double integrate(const Density& n, double a, double b, int pieces = 8);

// Number of granules per cell of a 1-D axis for a density.
std::vector<double> cellNumbers(const pbm::Axis& axis, const Density& n);

// sum |N_i - N_i,exact| / sum N_i,exact over the cells of an axis.
double relativeL1(const std::vector<double>& numerical, const std::vector<double>& exact);

// exp(-z) I1(z), accurate for all z >= 0.
double scaledBesselI1(double z);

// Constant kernel from n0 = (N0/v0) exp(-v/v0) (Scott 1968).
Density constantKernelExponential(double n0, double v0, double tau);
// Sum kernel beta1 (u + v) from the same start, at t.
Density sumKernelExponential(double n0, double v0, double beta1, double t);
// Binary uniform breakage, S = v, b = 2/u, from exp(-v) (Ziff & McGrady 1985).
Density ziffMcGrady(double t);

} // namespace pbmtest
