/*---------------------------------------------------------------------------*\
Function
    Foam::reconstructFaceFlux

Description
    Cell vectors from face values s_f (a flux, or a flux over a face
    coefficient): what fvc::reconstruct computes,

        v_c = inv(sum_f n_f Sf_f) & sum_f n_f s_f,

    with each cell's tensor inverted and applied cell by cell.

    Why not fvc::reconstruct: in OpenFOAM v1912 it returns
    inv(surfaceSum(SfHat*Sf)) & surfaceSum(SfHat*ssf), and the inner product
    of the tensor field with the tmp vector field writes its result into
    that tmp's own storage, through the __restrict__ pointers of the field
    loops (ListLoopM.H, FieldM.H): compiled here the x component is stored
    before y and z are computed from it, so all but the x components come
    out wrong wherever the tensor is not diagonal (any non-orthogonal or
    curved cell: the O-grid of granu-bowl-geometry), e.g. (-2.6, 4650, 2690)
    for (-2.6, 2.7, 9.9) m/s2 in a bowl corner cell; the fluid velocity then
    blows up within a few coupling steps. On a Cartesian box the tensor is
    diagonal and the fault does not show. Here nothing is computed in place.

    Directions a 2-D mesh does not resolve get unity on the diagonal before
    the inverse and zero after, as OpenFOAM's inv does.

\*---------------------------------------------------------------------------*/

#ifndef reconstructFaceFlux_H
#define reconstructFaceFlux_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "extrapolatedCalculatedFvPatchFields.H"

namespace Foam
{

inline tmp<volVectorField> reconstructFaceFlux(const surfaceScalarField& ssf)
{
    const fvMesh& mesh = ssf.mesh();
    const labelUList& owner = mesh.owner();
    const labelUList& neighbour = mesh.neighbour();
    const vectorField& Sf = mesh.Sf().primitiveField();
    const scalarField& magSf = mesh.magSf().primitiveField();
    const scalarField& s = ssf.primitiveField();

    tensorField faceSum(mesh.nCells(), Zero);
    vectorField valueSum(mesh.nCells(), Zero);

    forAll(owner, facei)
    {
        const vector n(Sf[facei]/magSf[facei]);
        const tensor nSf(n*Sf[facei]);
        const vector ns(n*s[facei]);
        faceSum[owner[facei]] += nSf;
        faceSum[neighbour[facei]] += nSf;
        valueSum[owner[facei]] += ns;
        valueSum[neighbour[facei]] += ns;
    }

    forAll(mesh.boundary(), patchi)
    {
        const fvPatch& patch = mesh.boundary()[patchi];
        const labelUList& faceCells = patch.faceCells();
        const vectorField& pSf = patch.Sf();
        const scalarField& pMagSf = patch.magSf();
        const scalarField& ps = ssf.boundaryField()[patchi];
        forAll(faceCells, facei)
        {
            const vector n(pSf[facei]/pMagSf[facei]);
            faceSum[faceCells[facei]] += n*pSf[facei];
            valueSum[faceCells[facei]] += n*ps[facei];
        }
    }

    // Unresolved directions of a 2-D mesh (geometricD -1)
    tensor unresolved(Zero);
    const Vector<label>& directions = mesh.geometricD();
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        if (directions[d] < 0)
        {
            unresolved.replace(4*d, 1);   // diagonal component d
        }
    }

    tmp<volVectorField> tresult
    (
        new volVectorField
        (
            IOobject
            (
                "reconstructFaceFlux(" + ssf.name() + ')',
                ssf.instance(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh,
            dimensioned<vector>(ssf.dimensions()/dimArea, Zero),
            extrapolatedCalculatedFvPatchVectorField::typeName
        )
    );
    vectorField& result = tresult.ref().primitiveFieldRef();
    forAll(result, celli)
    {
        const tensor inverse(inv(faceSum[celli] + unresolved) - unresolved);
        result[celli] = inverse & valueSum[celli];
    }
    tresult.ref().correctBoundaryConditions();

    return tresult;
}


inline tmp<volVectorField> reconstructFaceFlux
(
    const tmp<surfaceScalarField>& tssf
)
{
    tmp<volVectorField> tresult(reconstructFaceFlux(tssf()));
    tssf.clear();
    return tresult;
}

} // End namespace Foam

#endif
