#include "support/Analytic.hpp"

#include <cmath>
#include <vector>

namespace pbmtest {

double integrate(const Density& n, double a, double b, int pieces)
{
    static const double x[8] = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274, 0.6178762444026438,
                                0.7554044083550030, 0.8656312023878318, 0.9445750230732326, 0.9894009349916499};
    static const double w[8] = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025, 0.1495959888165767,
                                0.1246289712555339, 0.0951585116824928, 0.0622535239386479, 0.0271524594117541};
    double sum = 0.0;
    const double h = (b - a) / pieces;
    for (int p = 0; p < pieces; ++p) {
        const double mid = a + (p + 0.5) * h, half = 0.5 * h;
        for (int i = 0; i < 8; ++i) sum += half * w[i] * (n(mid - half * x[i]) + n(mid + half * x[i]));
    }
    return sum;
}

std::vector<double> cellNumbers(const pbm::Axis& axis, const Density& n)
{
    std::vector<double> out(axis.size());
    for (int i = 0; i < axis.size(); ++i) out[i] = integrate(n, axis.lowerEdge(i), axis.upperEdge(i));
    return out;
}

double relativeL1(const std::vector<double>& numerical, const std::vector<double>& exact)
{
    double diff = 0.0, total = 0.0;
    for (std::size_t i = 0; i < exact.size(); ++i) {
        diff += std::abs(numerical[i] - exact[i]);
        total += exact[i];
    }
    return diff / total;
}

double scaledBesselI1(double z)
{
    if (z < 500.0) return std::exp(-z) * std::cyl_bessel_i(1.0, z);
    // Large-argument expansion: I1(z) e^-z = (2 pi z)^-1/2 (1 - 3/(8z) - 15/(128 z^2) - 315/(3072 z^3)).
    const double r = 1.0 / z;
    return (1.0 - 0.375 * r - 0.1171875 * r * r - 0.1025390625 * r * r * r) / std::sqrt(2.0 * M_PI * z);
}

Density constantKernelExponential(double n0, double v0, double tau)
{
    return [=](double v) { return 4.0 * n0 / (v0 * (tau + 2.0) * (tau + 2.0)) * std::exp(-2.0 * v / (v0 * (tau + 2.0))); };
}

Density sumKernelExponential(double n0, double v0, double beta1, double t)
{
    const double T = 1.0 - std::exp(-beta1 * n0 * v0 * t);
    return [=](double v) {
        if (v <= 0.0) return n0 * (1.0 - T) / v0; // limit of I1(z)/v as v -> 0
        const double x = v / v0, z = 2.0 * x * std::sqrt(T);
        // exp(-(1+T)x) I1(z) = exp(-(1+T)x + z) * [exp(-z) I1(z)]
        return n0 * (1.0 - T) / (v * std::sqrt(T)) * std::exp(-(1.0 + T) * x + z) * scaledBesselI1(z);
    };
}

Density ziffMcGrady(double t)
{
    return [=](double v) { return (1.0 + t) * (1.0 + t) * std::exp(-v * (1.0 + t)); };
}

} // namespace pbmtest
