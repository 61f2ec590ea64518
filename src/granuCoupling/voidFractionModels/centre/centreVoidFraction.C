#include "centreVoidFraction.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace voidFractionModels
{
    defineTypeNameAndDebug(centre, 0);
    addToRunTimeSelectionTable(voidFractionModel, centre, dictionary);
}
}


Foam::voidFractionModels::centre::centre
(
    const dictionary& dict,
    const fvMesh& mesh,
    const meshSearch&
)
:
    voidFractionModel(typeName, dict, mesh, 3.0)
{}


void Foam::voidFractionModels::centre::particleVolume
(
    const demParticles& particles,
    scalarField& volume
) const
{
    volume = 0;
    forAll(particles.tag, i)
    {
        if (particles.cell[i] >= 0)
        {
            volume[particles.cell[i]] += particles.volume(i);
        }
    }
}
