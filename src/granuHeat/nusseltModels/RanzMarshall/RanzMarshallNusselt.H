/*---------------------------------------------------------------------------*\
Class
    Foam::nusseltModels::RanzMarshall

Description
    Ranz & Marshall (1952), a single sphere in an unbounded stream:

        Nu = 2 + 0.6 Re_p^(1/2) Pr^(1/3)

    Use for dilute regions (eps_f near 1): it ignores the neighbours, so in
    a packed or bubbling bed it underestimates the transfer at low Re_p.

\*---------------------------------------------------------------------------*/

#ifndef RanzMarshallNusselt_H
#define RanzMarshallNusselt_H

#include "nusseltModel.H"

namespace Foam
{
namespace nusseltModels
{

class RanzMarshall
:
    public nusseltModel
{
public:

    TypeName("RanzMarshall");

    explicit RanzMarshall(const dictionary& dict);

    scalar Nu(const flowState& state) const;
};

} // End namespace nusseltModels
} // End namespace Foam

#endif
