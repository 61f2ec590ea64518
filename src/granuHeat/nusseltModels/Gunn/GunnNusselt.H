/*---------------------------------------------------------------------------*\
Class
    Foam::nusseltModels::Gunn

Description
    Gunn (1978), fixed and fluidised beds, 0.35 <= eps_f <= 1,
    Re_p up to 1e5:

        Nu = (7 - 10 eps + 5 eps^2)(1 + 0.7 Re_p^0.2 Pr^(1/3))
           + (1.33 - 2.4 eps + 1.2 eps^2) Re_p^0.7 Pr^(1/3)

    The usual choice in dense beds; at eps_f = 1 it gives Nu = 2 +
    1.4 Re^0.2 Pr^(1/3) + 0.13 Re^0.7 Pr^(1/3), close to Ranz-Marshall.

\*---------------------------------------------------------------------------*/

#ifndef GunnNusselt_H
#define GunnNusselt_H

#include "nusseltModel.H"

namespace Foam
{
namespace nusseltModels
{

class Gunn
:
    public nusseltModel
{
public:

    TypeName("Gunn");

    explicit Gunn(const dictionary& dict);

    scalar Nu(const flowState& state) const;
};

} // End namespace nusseltModels
} // End namespace Foam

#endif
