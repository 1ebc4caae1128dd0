#include "couplingModel.H"

namespace Foam
{
namespace cfdDem
{
    defineTypeNameAndDebug(couplingModel, 0);
    defineRunTimeSelectionTable(couplingModel, dictionary);
}
}

Foam::cfdDem::couplingModel::couplingModel(const dictionary& dict, const fvMesh& mesh)
:
    dict_(dict),
    mesh_(mesh)
{}

Foam::autoPtr<Foam::cfdDem::couplingModel>
Foam::cfdDem::couplingModel::New(const dictionary& dict, const fvMesh& mesh)
{
    const word modelType(dict.get<word>("couplingModel"));
    Info<< "couplingModel " << modelType << nl;

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "couplingModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    return cstrIter()(dict, mesh);
}
