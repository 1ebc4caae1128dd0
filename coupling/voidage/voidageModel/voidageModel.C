#include "voidageModel.H"

namespace Foam
{
namespace cfdDem
{
    defineTypeNameAndDebug(voidageModel, 0);
    defineRunTimeSelectionTable(voidageModel, dictionary);
}
}

Foam::autoPtr<Foam::cfdDem::voidageModel>
Foam::cfdDem::voidageModel::New(const dictionary& dict, const fvMesh& mesh)
{
    const word name(dict.getOrDefault<word>("voidage", "centre"));
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup(dict, "voidage", name, *dictionaryConstructorTablePtr_)
            << exit(FatalIOError);
    }
    return cstrIter()(dict, mesh);
}

Foam::label Foam::cfdDem::voidageModel::solidVolume
(
    const particleCloud& P,
    const particleLocator& locate,
    scalarField& Vs,
    const std::function<void(scalarField&)>& sumFound
) const
{
    Vs.setSize(mesh_.nCells());
    Vs = 0;
    scalarField found(P.n, 0.0);
    distribute(P, locate, Vs, found);
    label weighed = 0;
    for (label i = 0; i < P.n; ++i) weighed += found[i] > 0 || P.cell[i] >= 0;

    if (Pstream::parRun() && !centreOnly())
    {
        if (P.distributed)
        {
            sumFound(found);
        }
        else
        {
            Pstream::listCombineGather(found, plusEqOp<scalar>());
            Pstream::listCombineScatter(found);
        }
    }

    // the rest (beyond walls) to the centre's cell
    for (label i = 0; i < P.n; ++i)
    {
        const label c = P.cell[i];
        if (c >= 0 && found[i] < 1)
        {
            Vs[c] += (1 - found[i])*P.volume(i);
        }
    }
    return weighed;
}
