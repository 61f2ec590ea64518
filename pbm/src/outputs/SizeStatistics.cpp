#include "outputs/SizeStatistics.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace pbm {

int SieveSeries::classOf(double d) const
{
    for (std::size_t c = 0; c < screens.size(); ++c)
        if (d >= screens[c]) return static_cast<int>(c);
    return static_cast<int>(screens.size());
}

std::array<double, 2> geometricMeanAndDeviation(const std::vector<double>& mass, const std::vector<double>& diameter)
{
    double w = 0.0, lnMean = 0.0;
    for (std::size_t i = 0; i < mass.size(); ++i) { w += mass[i]; lnMean += mass[i] * std::log(diameter[i]); }
    if (!(w > 0.0)) return {0.0, 0.0};
    lnMean /= w;
    double var = 0.0;
    for (std::size_t i = 0; i < mass.size(); ++i) var += mass[i] * std::pow(std::log(diameter[i]) - lnMean, 2);
    return {std::exp(lnMean), std::exp(std::sqrt(var / w))};
}

namespace {

// Diameter below which a fraction p of the volume lies: bins sorted by
// diameter, cumulative volume interpolated linearly in ln d between bins.
double volumePercentile(const std::vector<std::pair<double, double>>& sorted, double total, double p)
{
    double cumulative = 0.0;
    for (std::size_t i = 0; i < sorted.size(); ++i) {
        const double next = cumulative + sorted[i].second / total;
        if (next >= p) {
            if (i == 0 || sorted[i].second == 0.0) return sorted[i].first;
            const double f = (p - cumulative) / (next - cumulative);
            return std::exp(std::log(sorted[i - 1].first) + f * (std::log(sorted[i].first) - std::log(sorted[i - 1].first)));
        }
        cumulative = next;
    }
    return sorted.back().first;
}

} // namespace

SizeStatistics sizeStatistics(const Grid& grid, const Material& material, const Eigen::VectorXd& numbers,
                              const SieveSeries& sieves)
{
    SizeStatistics out;
    std::vector<std::pair<double, double>> byDiameter; // (d um, volume)
    std::vector<double> sieveMass(sieves.classCount(), 0.0);
    out.sieveNumber.assign(sieves.classCount(), 0.0);
    for (int b = 0; b < grid.binCount(); ++b) {
        const double n = std::max(0.0, numbers[b]);
        const double s = grid.solid(b), l = grid.liquid(b), g = grid.gas(b), d = 1e6 * grid.diameter(b);
        out.number += n;
        out.solidVolume += n * s;
        out.liquidVolume += n * l;
        out.gasVolume += n * g;
        out.volumeMoment2 += n * (s + l + g) * (s + l + g);
        byDiameter.emplace_back(d, n * (s + l + g));
        sieveMass[sieves.classOf(d)] += n * material.mass(s, l, g);
        out.sieveNumber[sieves.classOf(d)] += n;
    }
    const double volume = out.solidVolume + out.liquidVolume + out.gasVolume;
    if (volume > 0.0) {
        std::stable_sort(byDiameter.begin(), byDiameter.end());
        out.d10 = volumePercentile(byDiameter, volume, 0.1);
        out.d50 = volumePercentile(byDiameter, volume, 0.5);
        out.d90 = volumePercentile(byDiameter, volume, 0.9);
        out.liquidContent = material.liquidContent(out.solidVolume, out.liquidVolume);
        out.porosity = (out.liquidVolume + out.gasVolume) / volume;
        std::vector<double> mids(sieves.classCount());
        for (int c = 0; c < sieves.classCount(); ++c) mids[c] = sieves.midpoint(c);
        const auto gm = geometricMeanAndDeviation(sieveMass, mids);
        out.gmd = gm[0];
        out.gsd = gm[1];
    }
    const double totalMass = std::accumulate(sieveMass.begin(), sieveMass.end(), 0.0);
    for (double m : sieveMass) out.sieveMassFraction.push_back(totalMass > 0.0 ? m / totalMass : 0.0);
    return out;
}

} // namespace pbm
