#include "physics/CorrectionCoefficient.hpp"

namespace pbm {

double correctionCoefficient(const CorrectionInputs& in)
{
    const double tauU = in.sprayResidenceTime * in.sprayRate;
    return 0.8 - 0.25 * in.atomisationPressure + 0.01 * in.disintegrant - 0.2 * in.particleHeatingRate + 0.2 * tauU
           - 0.1 * (in.particleHeatingRate - 1.01) * (tauU - 4.68);
}

} // namespace pbm
