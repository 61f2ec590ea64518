#include "dividedVoidFraction.H"
#include "findParticleCell.H"
#include "addToRunTimeSelectionTable.H"
#include "Pstream.H"
#include "processorPolyPatch.H"
#include "Random.H"

namespace Foam
{
namespace voidFractionModels
{
    defineTypeNameAndDebug(divided, 0);
    addToRunTimeSelectionTable(voidFractionModel, divided, dictionary);
}
}


Foam::voidFractionModels::divided::divided
(
    const dictionary& dict,
    const fvMesh& mesh,
    const meshSearch& search
)
:
    voidFractionModel(typeName, dict, mesh, 1.5),
    search_(search),
    magFaceAreas_(mag(mesh.faceAreas()))
{
    const scalar d = 1/std::sqrt(3.0);
    const vector directions[14] =
    {
        {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1},
        {d, d, d}, {d, d, -d}, {d, -d, d}, {d, -d, -d},
        {-d, d, d}, {-d, d, -d}, {-d, -d, d}, {-d, -d, -d}
    };
    // Shell k of 2 holds the volume fraction between k/2 and (k+1)/2; its
    // sample radius halves that volume: r = ((k + 1/2)/2)^(1/3) R.
    const label nShells = 2;
    offsets_.setSize(nShells*14);
    label n = 0;
    for (label k = 0; k < nShells; ++k)
    {
        const scalar r = std::cbrt((k + 0.5)/nShells);
        for (const vector& dir : directions)
        {
            offsets_[n++] = r*dir;
        }
    }

    DynamicList<label> faces;
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (isA<processorPolyPatch>(pp))
        {
            faces.append(identity(pp.size(), pp.start()));
        }
    }
    if (faces.size())
    {
        // Slightly extended, as OpenFOAM's own face trees: no face on the
        // edge of the box
        Random rndGen(123456);
        const treeBoundBox bb
        (
            treeBoundBox(boundBox(mesh.points(), false)).extend(rndGen, 1e-4)
        );
        processorFaces_.reset
        (
            new indexedOctree<treeDataFace>
            (
                treeDataFace(false, mesh, faces), bb, 8, 10, 3.0
            )
        );
    }
}


Foam::label Foam::voidFractionModels::divided::processorFaceCell
(
    const point& centre,
    const scalar R
) const
{
    if (!processorFaces_.valid())
    {
        return -1;
    }
    const pointIndexHit nearest = processorFaces_->findNearest(centre, sqr(R));
    if (!nearest.hit())
    {
        return -1;
    }
    const label facei = processorFaces_->shapes().faceLabels()[nearest.index()];
    return mesh_.faceOwner()[facei];
}


void Foam::voidFractionModels::divided::reachCells
(
    const point& centre,
    const scalar radius,
    const label centreCell
) const
{
    const labelList& owner = mesh_.faceOwner();
    const labelList& neighbour = mesh_.faceNeighbour();
    const vectorField& faceAreas = mesh_.faceAreas();
    const vectorField& faceCentres = mesh_.faceCentres();
    const cellList& cells = mesh_.cells();

    reached_.clear();
    facePoint_.clear();
    faceNormal_.clear();
    reached_.append(reachedCell{centreCell, 0, 0});

    // Breadth first from the centre's cell; reached_ is also the queue
    for (label k = 0; k < reached_.size(); ++k)
    {
        const label celli = reached_[k].cell;
        const label first = facePoint_.size();
        neighbours_.clear();
        bool unreachable = false;
        for (const label facei : cells[celli])
        {
            // Outward normal times the face area, as pointInCell has it
            const vector normal =
                owner[facei] == celli ? faceAreas[facei] : -faceAreas[facei];
            const scalar outside = (centre - faceCentres[facei]) & normal;
            const scalar reach = radius*magFaceAreas_[facei];
            if (outside >= reach)
            {
                // The whole sphere is beyond this face: no sample here
                unreachable = true;
                break;
            }
            if (outside > -reach)
            {
                facePoint_.append(faceCentres[facei]);
                faceNormal_.append(normal);
                if (facei < mesh_.nInternalFaces())
                {
                    neighbours_.append
                    (
                        owner[facei] == celli ? neighbour[facei] : owner[facei]
                    );
                }
            }
        }
        if (unreachable)
        {
            facePoint_.setSize(first);
            faceNormal_.setSize(first);
            reached_[k].nFaces = -1;
            continue;
        }
        reached_[k].firstFace = first;
        reached_[k].nFaces = facePoint_.size() - first;
        for (const label celln : neighbours_)
        {
            bool known = false;
            for (const reachedCell& r : reached_)
            {
                if (r.cell == celln)
                {
                    known = true;
                    break;
                }
            }
            if (!known)
            {
                reached_.append(reachedCell{celln, 0, 0});
            }
        }
    }
}


void Foam::voidFractionModels::divided::particleVolume
(
    const demParticles& particles,
    scalarField& volume
) const
{
    volume = 0;
    const scalar share = 1.0/offsets_.size();
    labelList nFound(particles.size(), 0);

    forAll(particles.tag, i)
    {
        const point& centre = particles.position[i];
        const scalar R = particles.radius[i];
        const label centreCell = particles.cell[i];

        // Centre on another rank: only a sphere reaching this rank's
        // processor faces has sample points here; search those, walking
        // from the face's cell, then from the last point found
        label seed = -1;
        if (centreCell >= 0)
        {
            reachCells(centre, R, centreCell);
        }
        else
        {
            seed = processorFaceCell(centre, R);
            if (seed < 0)
            {
                continue;
            }
        }
        const scalar pointVolume = share*particles.volume(i);
        for (const vector& offset : offsets_)
        {
            const point x = centre + R*offset;
            label celli;
            if (centreCell >= 0)
            {
                celli = reachedCellHolding(x);
            }
            else
            {
                celli = findParticleCell(search_, x, seed);
                if (celli >= 0)
                {
                    seed = celli;
                }
            }
            if (celli >= 0)
            {
                volume[celli] += pointVolume;
                ++nFound[i];
            }
        }
    }

    if (Pstream::parRun())
    {
        Pstream::listCombineGather(nFound, plusEqOp<label>());
        Pstream::listCombineScatter(nFound);
    }
    forAll(particles.tag, i)
    {
        if (particles.cell[i] >= 0)
        {
            volume[particles.cell[i]] +=
                (offsets_.size() - nFound[i])*share*particles.volume(i);
        }
    }
}
