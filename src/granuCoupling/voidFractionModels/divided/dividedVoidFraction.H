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
    as the global exchange provides). A particle whose centre is on another
    rank is searched here only when it reaches within its radius of one of
    this rank's processor faces (a face octree): from its centre a sample
    point can enter this rank's part only through such a face. The others,
    most of them, cost one tree query instead of 28 failing cell searches.

    Finding the cells: for each particle whose centre is on this rank, the
    cells its sphere may reach are gathered once, by a walk from the
    centre's cell across the faces whose plane passes within the radius,
    each with just those faces (FACE_PLANES, as the mesh search): a sample
    point strictly inside the sphere is always on the inner side of the
    other faces, and no sample can lie in a cell with a face plane that
    the sphere does not reach from the inside. Each sample point is then
    tested against these few planes, centre's cell first, with the same
    arithmetic as polyMesh::pointInCell, so the cells found are those of a
    search (convex cells with planar faces, as the search assumes).

\*---------------------------------------------------------------------------*/

#ifndef dividedVoidFraction_H
#define dividedVoidFraction_H

#include "voidFractionModel.H"
#include "meshSearch.H"
#include "DynamicList.H"
#include "indexedOctree.H"
#include "treeDataFace.H"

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

    //- Face area magnitudes (the mesh does not move)
    const scalarField magFaceAreas_;

    //- This rank's faces on processor patches (null in serial, or with
    //  none): where other ranks' particles may reach into this rank
    autoPtr<indexedOctree<treeDataFace>> processorFaces_;

    //- Owner cell of the processor face nearest to a particle centre
    //  within distance R (a walk seed), or -1 when none is that close
    label processorFaceCell(const point& centre, const scalar R) const;

    //- A cell the current particle's sample points may lie in, and the
    //  range of its faces in facePoint_/faceNormal_ that can reject one
    struct reachedCell
    {
        label cell;
        label firstFace;
        label nFaces;
    };

    //- Work lists, kept between calls (no allocation per particle)
    mutable DynamicList<reachedCell> reached_;
    mutable DynamicList<point> facePoint_;
    mutable DynamicList<vector> faceNormal_;
    mutable DynamicList<label> neighbours_;

    //- Gather reached_ for a sphere whose centre lies in centreCell
    void reachCells
    (
        const point& centre,
        const scalar radius,
        const label centreCell
    ) const;

    //- The reached cell holding x, or -1 (outside this rank's mesh)
    inline label reachedCellHolding(const point& x) const
    {
        for (const reachedCell& r : reached_)
        {
            bool inside = r.nFaces >= 0;
            const label end = r.firstFace + r.nFaces;
            for (label f = r.firstFace; inside && f < end; ++f)
            {
                inside = ((x - facePoint_[f]) & faceNormal_[f]) <= 0;
            }
            if (inside)
            {
                return r.cell;
            }
        }
        return -1;
    }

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
