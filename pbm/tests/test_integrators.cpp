// Integrators on exchange between two compartments (eqs 6.22-6.23) with
// constant rates, which has the exact solution
//     N_top(t) = N_inf + (N_top(0) - N_inf) exp(-(psi1 + psi2) t),
//     N_inf = psi1/(psi1 + psi2) N_total.
// - Dormand-Prince 5(4) at relTol 1e-9 within 1e-7, Bogacki-Shampine 3(2) at
//   relTol 1e-6 within 1e-4 (relative);
// - explicit Euler: first order (the error ratio between cflFraction 0.02 and
//   0.01 gives an observed order within 0.9..1.1);
// - Strang splitting of the same exchange into its two directions (each a
//   Transfer of its own): second order in the split step (observed order
//   between steps 0.5 s and 0.25 s within 1.8..2.2), number conserved to 1e-12;
// - failures are errors, not clips: explicit Euler at 3x its emptying time
//   reports a negative density; a step floor above the needed step, and a NaN
//   from a rate, are reported as IntegrationError.
#include <cmath>

#include "integrators/EmbeddedRungeKutta.hpp"
#include "integrators/ExplicitEuler.hpp"
#include "integrators/StrangSplitting.hpp"
#include "mechanisms/transfer/Transfer.hpp"
#include "support/Check.hpp"
#include "support/Runs.hpp"

using namespace pbm;
using namespace pbmtest;

namespace {

const double psiUp = 0.3, psiDown = 0.7, t1 = 5.0;

struct Exchange {
    Grid grid = solidOnlyGrid(Axis::uniform(1.0, 1.0, 1));
    Model model;
    Exchange()
    {
        std::vector<std::vector<Eigen::VectorXd>> rates(2, std::vector<Eigen::VectorXd>(2, Eigen::VectorXd::Zero(1)));
        rates[1][0] = Eigen::VectorXd::Constant(1, psiUp);   // bottom (1) to top (0)
        rates[0][1] = Eigen::VectorXd::Constant(1, psiDown); // top to bottom
        model.add(std::make_unique<Transfer>(grid, rates));
    }
    PopulationState start() const
    {
        PopulationState s(1, 2);
        s.number(0)[0] = 0.0;
        s.number(1)[0] = 1.0;
        return s;
    }
    static double exactTop(double t)
    {
        const double nInf = psiUp / (psiUp + psiDown);
        return nInf + (0.0 - nInf) * std::exp(-(psiUp + psiDown) * t);
    }
    double errorWith(const Integrator& integrator) const
    {
        PopulationState s = start();
        solve(model, s, 0.0, t1, integrator);
        return std::abs(s.number(0)[0] - exactTop(t1)) / exactTop(t1);
    }
};

template <class F>
std::string errorMessage(F run)
{
    try {
        run();
    } catch (const IntegrationError& e) {
        return e.what();
    }
    return "";
}

} // namespace

int main()
{
    Checks check;
    const Exchange exchange;
    EmbeddedRungeKuttaSettings tight;
    tight.relTol = 1e-9;
    check.atMost("Dormand-Prince 5(4), relTol 1e-9: relative error", exchange.errorWith(EmbeddedRungeKutta(dormandPrince54(), tight)), 1e-7);
    EmbeddedRungeKuttaSettings loose;
    loose.relTol = 1e-6;
    check.atMost("Bogacki-Shampine 3(2), relTol 1e-6: relative error", exchange.errorWith(EmbeddedRungeKutta(bogackiShampine32(), loose)), 1e-4);

    // Explicit Euler's step is set by the emptying time of the top compartment
    // (1/psiDown): take a fixed fraction of it by capping the step.
    auto euler = [](double fraction) {
        ExplicitEulerSettings s;
        s.cflFraction = 1.0;
        s.maxStep = fraction / psiDown;
        return ExplicitEuler(s);
    };
    const double e1 = exchange.errorWith(euler(0.02)), e2 = exchange.errorWith(euler(0.01));
    std::printf("explicit Euler errors: %.4e (step 0.02/psi), %.4e (0.01/psi)\n", e1, e2);
    check.absolute("explicit Euler observed order", std::log(e1 / e2) / std::log(2.0), 1.0, 0.1);

    {
        std::vector<std::vector<Eigen::VectorXd>> up(2, std::vector<Eigen::VectorXd>(2, Eigen::VectorXd::Zero(1))), down = up;
        up[1][0] = Eigen::VectorXd::Constant(1, psiUp);
        down[0][1] = Eigen::VectorXd::Constant(1, psiDown);
        const Transfer upward(exchange.grid, up), downward(exchange.grid, down);
        const RateFunction slow = [&](const PopulationState& y, PopulationState& r) { r.setZero(); upward.addRate(y, r); };
        const RateFunction fast = [&](const PopulationState& y, PopulationState& r) { r.setZero(); downward.addRate(y, r); };
        const EmbeddedRungeKutta inner = dormandPrince(1e-12);
        double errors[2];
        for (int i = 0; i < 2; ++i) {
            PopulationState s = exchange.start();
            double slowStep = 0.0, fastStep = 0.0;
            StrangSplitting(inner, i == 0 ? 0.5 : 0.25).advance(s, 0.0, t1, slow, fast, slowStep, fastStep);
            errors[i] = std::abs(s.number(0)[0] - Exchange::exactTop(t1)) / Exchange::exactTop(t1);
            if (i == 0) check.relative("Strang splitting keeps the number", s.number(0)[0] + s.number(1)[0], 1.0, 1e-12);
        }
        std::printf("Strang splitting errors: %.4e (0.5 s), %.4e (0.25 s)\n", errors[0], errors[1]);
        check.absolute("Strang splitting observed order", std::log(errors[0] / errors[1]) / std::log(2.0), 2.0, 0.2);
    }

    ExplicitEulerSettings tooLarge;
    tooLarge.cflFraction = 3.0;
    const std::string negative = errorMessage([&] {
        PopulationState s = exchange.start();
        s.number(0)[0] = 1.0;
        solve(exchange.model, s, 0.0, t1, ExplicitEuler(tooLarge));
    });
    std::printf("message: %s\n", negative.c_str());
    check.isTrue("explicit Euler beyond its stability limit reports a negative density",
                 negative.find("negative number density") != std::string::npos);

    EmbeddedRungeKuttaSettings floor;
    floor.relTol = 1e-12;
    floor.minStep = 1.0;
    const std::string tooSmall = errorMessage([&] {
        PopulationState s = exchange.start();
        solve(exchange.model, s, 0.0, t1, EmbeddedRungeKutta(dormandPrince54(), floor));
    });
    std::printf("message: %s\n", tooSmall.c_str());
    check.isTrue("a step below the floor is reported", tooSmall.find("fell below the floor") != std::string::npos);

    const std::string nan = errorMessage([&] {
        PopulationState s = exchange.start();
        ExplicitEuler().advance(s, 0.0, 1.0, [](const PopulationState&, PopulationState& r) {
            r.setZero();
            r.number(0)[0] = std::nan("");
        });
    });
    std::printf("message: %s\n", nan.c_str());
    check.isTrue("a NaN from a rate is reported", nan.find("non-finite") != std::string::npos);
    return check.exitCode();
}
