/*---------------------------------------------------------------------------*\
Class
    Foam::dragModels::DiFelice

Description
    Di Felice (1994): single-particle drag corrected by eps^(2 - chi),

        F = 0.5 C_D rho (pi d^2/4) eps^(2 - chi) |w| w,
        C_D = (0.63 + 4.8/sqrt(Re))^2,
        chi = 3.7 - 0.65 exp(-(1.5 - log10 Re)^2/2),

    w = u_f - v, Re = eps rho d |w|/mu. No coefficients.

\*---------------------------------------------------------------------------*/

#ifndef DiFeliceDrag_H
#define DiFeliceDrag_H

#include "dragModel.H"

namespace Foam
{
namespace dragModels
{

class DiFelice
:
    public dragModel
{
public:

    TypeName("DiFelice");

    explicit DiFelice(const dictionary& dict);

    coupledForce force(const flowState& state) const;
};

} // End namespace dragModels
} // End namespace Foam

#endif
