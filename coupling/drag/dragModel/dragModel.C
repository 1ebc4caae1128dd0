#include "dragModel.H"
#include "error.H"

namespace Foam
{
namespace cfdDem
{
    defineTypeNameAndDebug(dragModel, 0);
    defineRunTimeSelectionTable(dragModel, dictionary);
}
}

Foam::autoPtr<Foam::cfdDem::dragModel>
Foam::cfdDem::dragModel::New(const dictionary& dict, scalar rhoF, scalar muF)
{
    const word name(dict.getOrDefault<word>("drag", "DiFelice"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup(dict, "drag", name, *dictionaryConstructorTablePtr_)
            << exit(FatalIOError);
    }
    return cstrIter()(dict, rhoF, muF);
}
