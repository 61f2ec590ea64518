/*---------------------------------------------------------------------------*\
Class
    Foam::voidFractionModels::divided

Description
    Each particle's volume is split over 28 sample points of equal volume
    share: two shells of equal volume (sample radii at the middle of each
    shell's volume, 0.630 R and 0.909 R) times 14 directions (6 axes, 8
    diagonals). Each point's share goes to the cell holding it; shares whose
    point is outside the mesh (particle touching a wall, or reaching across
    a cyclic patch: not mapped to the periodic image) go to the centre's
    cell, so the total is kept. Robust down to cells of 1.5-3 diameters
    (minCellSizeRatio default 1.5).

    Parallel: sample points may lie in another rank's part of the mesh; the
    number of points found is summed over the ranks before the remainder
    goes to the centre's cell (relies on every rank seeing every particle,
    as the global exchange provides).

\*---------------------------------------------------------------------------*/

#ifndef dividedVoidFraction_H
#define dividedVoidFraction_H

#include "voidFractionModel.H"
#include "meshSearch.H"

namespace Foam
{
namespace voidFractionModels
{

class divided
:
    public voidFractionModel
{
    const meshSearch& search_;

    //- Sample point offsets in units of the particle radius
    vectorField offsets_;

public:

    TypeName("divided");

    divided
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
