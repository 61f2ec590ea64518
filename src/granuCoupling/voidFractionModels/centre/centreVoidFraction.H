/*---------------------------------------------------------------------------*\
Class
    Foam::voidFractionModels::centre

Description
    The whole particle volume goes to the cell holding its centre. Fast and
    noisy; needs cells several particle diameters across
    (minCellSizeRatio default 3).

\*---------------------------------------------------------------------------*/

#ifndef centreVoidFraction_H
#define centreVoidFraction_H

#include "voidFractionModel.H"

namespace Foam
{
namespace voidFractionModels
{

class centre
:
    public voidFractionModel
{
public:

    TypeName("centre");

    centre
    (
        const dictionary& dict,
        const fvMesh& mesh,
        const meshSearch& search
    );

    void particleVolume
    (
        const demParticles& particles,
        scalarField& volume
    ) const;
};

} // End namespace voidFractionModels
} // End namespace Foam

#endif
