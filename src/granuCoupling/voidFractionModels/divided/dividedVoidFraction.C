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
        // Most sample points share the centre's cell: start there
        label seed = particles.cell[i];
        for (const vector& offset : offsets_)
        {
            const label celli =
                findParticleCell(search_, centre + R*offset, seed);
            if (celli >= 0)
            {
                volume[celli] += pointVolume;
                ++nFound[i];
                if (particles.cell[i] < 0)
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
