#pragma once
// Correction coefficient theta_cf of eq 6.33.
#include <string>

namespace pbm {

struct CorrectionInputs {
    double atomisationPressure;   // A, bar
    double disintegrant;          // D, % w/w
    double particleHeatingRate;   // R_Tp, K/s
    double sprayResidenceTime;    // tau_spray, s
    double sprayRate;             // u_spray, g/min
};

double correctionCoefficient(const CorrectionInputs& in);

} // namespace pbm
