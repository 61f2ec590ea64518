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
// - the additive pair ARK3(2)4L[2]SA (kennedyCarpenter32): its tableau meets
//   the order conditions (order 3 for each part and their coupling, 2 for the
//   embedded weights) to 1e-12; with the up-flow implicit and the down-flow
//   explicit it shows order 3 at fixed steps 0.25 and 0.125 s (2.7..3.3);
//   with a stiff implicit up-flow (psi 300/s, relaxing in 3 ms) it meets the
//   exact solution at 50 s within 1e-5 at relTol 1e-6 in at most 150 steps
//   (the transient's), where Dormand-Prince, explicit, needs more than 3000;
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

    {
        const ButcherTableau ark = kennedyCarpenter32();
        const int n = static_cast<int>(ark.b.size());
        // Order conditions of each part (A = explicit or implicit matrix, rows
        // summing to the shared c): sum b = 1, sum b c = 1/2, sum b c^2 = 1/3,
        // sum b A c = 1/6. With b and c shared by the parts, the coupling
        // conditions of order 3 are these same sums.
        double worst = 0.0;
        for (const auto* a : {&ark.a, &ark.aImplicit}) {
            double sb = 0, sbc = 0, sbc2 = 0, sbac = 0;
            for (int i = 0; i < n; ++i) {
                double rowSum = 0.0, ac = 0.0;
                for (int j = 0; j < static_cast<int>((*a)[i].size()); ++j) {
                    rowSum += (*a)[i][j];
                    ac += (*a)[i][j] * ark.c[j];
                }
                worst = std::max(worst, std::abs(rowSum - ark.c[i]));
                sb += ark.b[i];
                sbc += ark.b[i] * ark.c[i];
                sbc2 += ark.b[i] * ark.c[i] * ark.c[i];
                sbac += ark.b[i] * ac;
            }
            worst = std::max({worst, std::abs(sb - 1.0), std::abs(sbc - 0.5), std::abs(sbc2 - 1.0 / 3), std::abs(sbac - 1.0 / 6)});
        }
        // The embedded weights: order 2.
        double sbh = 0, sbhc = 0;
        for (int i = 0; i < n; ++i) {
            sbh += ark.bEmbedded[i];
            sbhc += ark.bEmbedded[i] * ark.c[i];
        }
        worst = std::max({worst, std::abs(sbh - 1.0), std::abs(sbhc - 0.5)});
        check.atMost("ARK3(2)4L[2]SA order conditions, worst residual", worst, 1e-12);

        std::vector<std::vector<Eigen::VectorXd>> up(2, std::vector<Eigen::VectorXd>(2, Eigen::VectorXd::Zero(1))), down = up;
        down[0][1] = Eigen::VectorXd::Constant(1, psiDown);
        const Transfer downward(exchange.grid, down);
        const RateFunction explicitPart = [&](const PopulationState& y, PopulationState& r) { r.setZero(); downward.addRate(y, r); };
        // Up-flow psiUp (non-stiff) at fixed steps: the error ratio gives the order.
        up[1][0] = Eigen::VectorXd::Constant(1, psiUp);
        const Transfer upward(exchange.grid, up);
        double errors[2];
        for (int i = 0; i < 2; ++i) {
            EmbeddedRungeKuttaSettings fixed;
            fixed.relTol = 1e6; // never rejects: every step is maxStep
            fixed.maxStep = i == 0 ? 0.25 : 0.125;
            PopulationState s = exchange.start();
            EmbeddedRungeKutta(kennedyCarpenter32(), fixed).advance(s, 0.0, t1, explicitPart, upward);
            errors[i] = std::abs(s.number(0)[0] - Exchange::exactTop(t1)) / Exchange::exactTop(t1);
        }
        std::printf("kennedyCarpenter32 errors at fixed steps: %.4e (0.25 s), %.4e (0.125 s)\n", errors[0], errors[1]);
        check.absolute("kennedyCarpenter32 observed order", std::log(errors[0] / errors[1]) / std::log(2.0), 3.0, 0.3);

        // A stiff up-flow taken implicitly. Resolving its 3 ms transient to
        // relTol 1e-6 takes about 130 steps; after it, none are needed.
        const double psiStiff = 300.0, tStiff = 50.0;
        up[1][0] = Eigen::VectorXd::Constant(1, psiStiff);
        const Transfer stiff(exchange.grid, up);
        const double nInf = psiStiff / (psiStiff + psiDown);
        const double exact = nInf - nInf * std::exp(-(psiStiff + psiDown) * tStiff);
        EmbeddedRungeKuttaSettings tol;
        tol.relTol = 1e-6;
        PopulationState s = exchange.start();
        const StepReport imex = EmbeddedRungeKutta(kennedyCarpenter32(), tol).advance(s, 0.0, tStiff, explicitPart, stiff);
        check.relative("kennedyCarpenter32, stiff implicit exchange: top at 50 s", s.number(0)[0], exact, 1e-5);
        check.atMost("kennedyCarpenter32, stiff implicit exchange: steps to 50 s", static_cast<double>(imex.steps + imex.rejected), 150);
        PopulationState e = exchange.start();
        const StepReport dp = EmbeddedRungeKutta(dormandPrince54(), tol).advance(e, 0.0, tStiff, explicitPart, stiff);
        check.atLeast("Dormand-Prince (explicit) on the same stiff exchange: steps to 50 s", static_cast<double>(dp.steps), 3000);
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
