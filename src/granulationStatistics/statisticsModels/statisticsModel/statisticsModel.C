#include "statisticsModel.H"

namespace Foam
{
    defineTypeNameAndDebug(statisticsModel, 0);
    defineRunTimeSelectionTable(statisticsModel, dictionary);
}


Foam::statisticsModel::statisticsModel(const granulationStatistics& owner)
:
    owner_(owner)
{}


Foam::autoPtr<Foam::statisticsModel> Foam::statisticsModel::New
(
    const word& modelType,
    const dictionary& dict,
    const granulationStatistics& owner
)
{
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown granulation statistics model " << modelType
            << nl << nl << "Valid models:" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return cstrIter()(dict, owner);
}
