// The CFD-DEM exchange and the reported statistics.
// - Collision scaling: a DEM run of 40 000 particles and a population of
//   1.9e10 granules with the same class fractions give every granule the same
//   collision rate with each class, sum_j C_P1(i,j) N_j, to 1e-12; the round
//   trip DEM -> intensive -> DEM is exact to 1e-12.
// - Schedule: midway between runs in air flow and in inlet temperature the
//   interpolated values are the averages (1e-12); outside the runs they are
//   clamped; the flow rule gives 80 + 10 per 100 g within 80..130.
// - Sieve statistics (eqs 6.45-6.46): all mass in one class gives its midpoint
//   and GSD 1; equal masses in two classes give GMD sqrt(d1 d2) and
//   GSD exp(|ln(d1/d2)|/2) (1e-12); a population in bin (1,1,1) of Table 6.4
//   has d10 = d50 = d90 = 72.7 um (0.1 %), sits on the 53 um screen
//   (midpoint 79 um) and has liquid content rho_l l/(rho_s s) = 7.79 %;
//   1.8874e10 such granules weigh 2 kg (Table 6.5) within 0.1 %.
#include <cmath>

#include "case/Schedule.hpp"
#include "outputs/SizeStatistics.hpp"
#include "physics/CollisionScaling.hpp"
#include "support/Check.hpp"

using namespace pbm;

int main()
{
    pbmtest::Checks check;
    {
        Eigen::MatrixXd demPair(3, 3);
        demPair << 0.010, 0.004, 0.002, 0.004, 0.006, 0.001, 0.002, 0.001, 0.003; // per pair per s
        const Eigen::Vector3d fractions(0.5, 0.3, 0.2);
        const double nDem = 40000, nPbm = 1.9e10;
        const Eigen::MatrixXd omega = intensiveCollisionFrequency(demPair, nDem);
        const Eigen::MatrixXd pbmPair = pairCollisionFrequency(omega, nPbm);
        const Eigen::VectorXd perGranuleDem = demPair * (nDem * fractions);
        const Eigen::VectorXd perGranulePbm = pbmPair * (nPbm * fractions);
        for (int i = 0; i < 3; ++i)
            check.relative("collision rate per granule of class " + std::to_string(i + 1) + ", DEM vs population",
                           perGranulePbm[i], perGranuleDem[i], 1e-12);
        check.atMost("round trip DEM -> intensive -> DEM", (pairCollisionFrequency(omega, nDem) - demPair).cwiseAbs().maxCoeff() / demPair.maxCoeff(), 1e-12);
    }
    {
        auto conditions = [](double v) {
            CompartmentConditions k;
            k.collisionFrequency = Eigen::MatrixXd::Constant(2, 2, v);
            k.collisionRate = Eigen::VectorXd::Constant(2, 2 * v);
            k.meanSpeed = Eigen::VectorXd::Constant(2, 3 * v);
            k.transferRate = {Eigen::VectorXd::Constant(2, 4 * v)};
            k.sprayResidenceTime = 5 * v;
            k.particleHeatingRate = 6 * v;
            return std::vector<CompartmentConditions>{k};
        };
        std::vector<OperatingPoint> points = {{"a", 80, 303, conditions(1.0)}, {"b", 110, 303, conditions(2.0)},
                                              {"c", 80, 323, conditions(3.0)}, {"d", 110, 323, conditions(5.0)}};
        const Schedule schedule(FlowRule{}, points);
        const auto mid = schedule.interpolate(95, 313)[0];
        const double expected = 0.25 * (1.0 + 2.0 + 3.0 + 5.0);
        check.relative("bilinear midpoint: collision frequency", mid.collisionFrequency(0, 1), expected, 1e-12);
        check.relative("bilinear midpoint: collision rate", mid.collisionRate[1], 2 * expected, 1e-12);
        check.relative("bilinear midpoint: transfer rate", mid.transferRate[0][0], 4 * expected, 1e-12);
        check.relative("bilinear midpoint: heating rate", mid.particleHeatingRate, 6 * expected, 1e-12);
        check.relative("clamped above the runs", schedule.interpolate(200, 400)[0].meanSpeed[0], 3 * 5.0, 1e-12);
        check.relative("flow rule after 250 g", FlowRule{}.flowAt(250), 105, 1e-12);
        check.relative("flow rule capped at 130", FlowRule{}.flowAt(667), 130, 1e-12);
    }
    {
        const std::vector<double> d = {720, 505};
        auto one = geometricMeanAndDeviation({1.0, 0.0}, d);
        check.relative("one class: GMD = midpoint", one[0], 720, 1e-12);
        check.relative("one class: GSD = 1", one[1], 1.0, 1e-12);
        auto two = geometricMeanAndDeviation({2.0, 2.0}, d);
        check.relative("two equal classes: GMD = sqrt(d1 d2)", two[0], std::sqrt(720.0 * 505.0), 1e-12);
        check.relative("two equal classes: GSD", two[1], std::exp(0.5 * std::log(720.0 / 505.0)), 1e-12);

        const Grid grid(Axis::geometric(1.92e-13, 2.9, 8), Axis::geometric(7.66e-15, 5.0, 8), Axis::geometric(1.92e-15, 4.5, 8));
        Eigen::VectorXd n = Eigen::VectorXd::Zero(grid.binCount());
        n[0] = 1.8874e10;
        const SizeStatistics s = sizeStatistics(grid, Material{}, n);
        check.relative("bin (1,1,1): d10", s.d10, 72.7, 1e-3);
        check.relative("bin (1,1,1): d50", s.d50, 72.7, 1e-3);
        check.relative("bin (1,1,1): d90", s.d90, 72.7, 1e-3);
        check.relative("bin (1,1,1): sieve GMD on the 53 um screen", s.gmd, 0.5 * (53 + 105), 1e-12);
        check.relative("bin (1,1,1): liquid content", s.liquidContent, 1000 * 7.66e-15 / (512 * 1.92e-13), 1e-12);
        check.relative("1.8874e10 granules of bin (1,1,1) weigh the 2 kg of blend (Table 6.5 check)",
                       s.solidVolume * 512 + s.liquidVolume * 1000 + s.gasVolume * 1.225, 2.0, 1e-3);
    }
    return check.exitCode();
}
