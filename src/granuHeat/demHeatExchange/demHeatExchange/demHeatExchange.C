#include "demHeatExchange.H"

namespace Foam
{
    defineTypeNameAndDebug(demHeatExchange, 0);
    defineRunTimeSelectionTable(demHeatExchange, engine);
}


Foam::autoPtr<Foam::demHeatExchange> Foam::demHeatExchange::New
(
    const demExchange& dem,
    const dictionary& dict
)
{
    auto cstrIter = engineConstructorTablePtr_->cfind(dem.type());

    if (!cstrIter.found())
    {
        FatalErrorInFunction
            << "No heat exchange for exchange " << dem.type()
            << " (key exchange in " << dict.name()
            << "); heat transfer works with: "
            << engineConstructorTablePtr_->sortedToc()
            << exit(FatalError);
    }

    return cstrIter()(dem, dict);
}
