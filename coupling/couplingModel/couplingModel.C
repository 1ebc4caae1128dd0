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
    if (!dict.found("couplingModel"))
    {
        for (const entry& e : dict)
        {
            if (cfdemKey(e.keyword()))
            {
                FatalIOErrorInFunction(dict)
                    << "No entry 'couplingModel' in " << dict.name() << "; its entry '"
                    << e.keyword() << "' looks like a CFDEMcoupling couplingProperties."
                    << " Convert it with: cfddem import-cfdem <case>"
                    << " (keeps the original as constant/couplingProperties.cfdem)"
                    << exit(FatalIOError);
            }
        }
    }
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


bool Foam::cfdDem::couplingModel::cfdemKey(const word& key)
{
    // CFDEMcoupling's model selectors and the sub-dictionaries its tutorials
    // always carry (docs/cfdem-migration.md maps each one)
    static const wordList keys
    {
        "voidFractionModel", "dataExchangeModel", "forceModels", "locateModel",
        "meshMotionModel", "regionModel", "IOModel", "probeModel",
        "averagingModel", "clockModel", "smoothingModel", "momCoupleModels",
        "liggghtsCommandModels", "turbulenceModelType", "twoWayMPIProps",
        "syncMode", "solveFlow", "checkPeriodicCells", "dividedProps",
        "centreProps", "engineProps", "DiFeliceDragProps", "implicitCoupleProps"
    };
    return keys.found(key);
}
