/*---------------------------------------------------------------------------*\
Class
    Foam::dragModels::Gidaspow

Description
    Gidaspow (1994): Ergun below eps_f = 0.8, Wen & Yu above.

        eps_f <  0.8:  K/V_p = 150 (1-eps) mu/(eps d^2) + 1.75 rho |w|/d
        eps_f >= 0.8:  K/V_p = 0.75 C_D rho |w| eps^-1.65 / d,
                       C_D = 24/Re (1 + 0.15 Re^0.687)  (Re < 1000), 0.44

    (K = beta V_p/(1 - eps), w = u_f - v, Re = eps rho d |w|/mu.)

    GidaspowCoeffs
    {
        smoothSwitch  false;  // Huilin-Gidaspow arctan blend of the two
                              // branches instead of the jump at 0.8
    }

\*---------------------------------------------------------------------------*/

#ifndef GidaspowDrag_H
#define GidaspowDrag_H

#include "dragModel.H"

namespace Foam
{
namespace dragModels
{

class Gidaspow
:
    public dragModel
{
    const bool smoothSwitch_;

public:

    TypeName("Gidaspow");

    explicit Gidaspow(const dictionary& dict);

    coupledForce force(const flowState& state) const;
};

} // End namespace dragModels
} // End namespace Foam

#endif
