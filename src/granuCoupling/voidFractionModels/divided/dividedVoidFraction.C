#include "dividedVoidFraction.H"
#include "findParticleCell.H"
#include "addToRunTimeSelectionTable.H"
#include "Pstream.H"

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
    search_(search)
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
}


void Foam::voidFractionModels::divided::particleVolume
(
    const demParticles& particles,
    scalarField& volume
) const
{
    volume = 0;
    const boundBox& bounds = mesh_.bounds();
    const scalar share = 1.0/offsets_.size();

    const labelList& owner = mesh_.faceOwner();
    const vectorField& faceAreas = mesh_.faceAreas();
    const vectorField& faceCentres = mesh_.faceCentres();
    DynamicList<label> crossedFaces(6);

    labelList nFound(particles.size(), 0);
    forAll(particles.tag, i)
    {
        const point& centre = particles.position[i];
        const scalar R = particles.radius[i];
        if (!bounds.overlaps(centre, sqr(R)))
        {
            continue;
        }
        const scalar pointVolume = share*particles.volume(i);
        const label centreCell = particles.cell[i];

        // Faces of the centre's cell that the sphere crosses: a sample
        // point on the inner side of all of them is in the centre's cell
        // (convex cells with planar faces, as the plane-based search).
        crossedFaces.clear();
        if (centreCell >= 0)
        {
            for (const label facei : mesh_.cells()[centreCell])
            {
                const vector n =
                    (owner[facei] == centreCell ? 1 : -1)
                   *faceAreas[facei]/mag(faceAreas[facei]);
                if (((faceCentres[facei] - centre) & n) < R)
                {
                    crossedFaces.append(facei);
                }
            }
        }

        label seed = centreCell;
        for (const vector& offset : offsets_)
        {
            const point x = centre + R*offset;
            label celli = centreCell;
            label exitFace = -1;
            for (const label facei : crossedFaces)
            {
                const scalar outward =
                    (x - faceCentres[facei]) & faceAreas[facei];
                if ((owner[facei] == centreCell ? outward : -outward) > 0)
                {
                    exitFace = facei;
                    break;
                }
            }
            if (centreCell < 0)
            {
                celli = findParticleCell(search_, x, seed);
            }
            else if (exitFace >= 0)
            {
                // Usually in the cell across the face it left by
                celli = -1;
                if (mesh_.isInternalFace(exitFace))
                {
                    const label across =
                        owner[exitFace] == centreCell
                      ? mesh_.faceNeighbour()[exitFace]
                      : owner[exitFace];
                    if (mesh_.pointInCell(x, across, polyMesh::FACE_PLANES))
                    {
                        celli = across;
                    }
                }
                if (celli < 0)
                {
                    celli = findParticleCell(search_, x, seed);
                }
            }
            if (celli >= 0)
            {
                volume[celli] += pointVolume;
                ++nFound[i];
                if (centreCell < 0)
                {
                    seed = celli;
                }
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
