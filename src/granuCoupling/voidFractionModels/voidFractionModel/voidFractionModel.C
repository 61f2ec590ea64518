#include "voidFractionModel.H"

namespace Foam
{
    defineTypeNameAndDebug(voidFractionModel, 0);
    defineRunTimeSelectionTable(voidFractionModel, dictionary);
}


Foam::voidFractionModel::voidFractionModel
(
    const word& type,
    const dictionary& dict,
    const fvMesh& mesh,
    const scalar defaultMinCellSizeRatio
)
:
    mesh_(mesh),
    coeffs_(dict.subOrEmptyDict(type + "Coeffs")),
    minCellSizeRatio_
    (
        coeffs_.getOrDefault<scalar>
        (
            "minCellSizeRatio", defaultMinCellSizeRatio
        )
    )
{}


Foam::autoPtr<Foam::voidFractionModel> Foam::voidFractionModel::New
(
    const dictionary& dict,
    const fvMesh& mesh,
    const meshSearch& search
)
{
    const word modelType
    (
        dict.getOrDefault<word>("voidFractionModel", "divided")
    );

    Info<< "Selecting void fraction model " << modelType << endl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown voidFractionModel " << modelType << nl << nl
            << "Valid choices:" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter()(dict, mesh, search);
}
