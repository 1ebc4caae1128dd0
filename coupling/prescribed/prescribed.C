#include "prescribed.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace cfdDem
{
    defineTypeNameAndDebug(prescribed, 0);
    addToRunTimeSelectionTable(couplingModel, prescribed, dictionary);
}
}

Foam::cfdDem::prescribed::prescribed(const dictionary& dict, const fvMesh& mesh)
:
    couplingModel(dict, mesh)
{
    Info<< "prescribed: voidfraction, Ksl and Us held at their values in "
        << mesh.time().timeName() << "/" << nl << endl;
}

void Foam::cfdDem::prescribed::evolve
(
    const volVectorField&,
    const volScalarField&,
    volScalarField&,
    volScalarField&,
    volVectorField&
)
{}
