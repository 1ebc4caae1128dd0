#include "centreVoidage.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace cfdDem
{
    defineTypeNameAndDebug(centreVoidage, 0);
    addToRunTimeSelectionTable(voidageModel, centreVoidage, dictionary);
}
}

void Foam::cfdDem::centreVoidage::distribute
(
    const particleCloud& P,
    const particleLocator&,
    scalarField& Vs,
    scalarField& found
) const
{
    for (label i = 0; i < P.n; ++i)
    {
        const label c = P.cell[i];
        if (c >= 0)
        {
            Vs[c] += P.volume(i);
            found[i] = 1;
        }
    }
}
