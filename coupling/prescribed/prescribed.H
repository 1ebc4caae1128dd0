/*---------------------------------------------------------------------------*\
    cfdDem: prescribed   (couplingModel)

    The solver's test bench: voidfraction, Ksl and Us are the fields read
    from the start-time folder (0/) and are held fixed; no particles move.

    constant/couplingProperties:
        couplingModel   prescribed;
        modelType       B;          // or A; Ksl must belong to that form
\*---------------------------------------------------------------------------*/

#ifndef cfdDem_prescribed_H
#define cfdDem_prescribed_H

#include "couplingModel.H"

namespace Foam
{
namespace cfdDem
{

class prescribed
:
    public couplingModel
{
public:

    TypeName("prescribed");

    prescribed(const dictionary& dict, const fvMesh& mesh);

    virtual ~prescribed() = default;

    //- Leaves eps, Ksl and Us as read from 0/
    virtual void evolve
    (
        const volVectorField& U,
        const volScalarField& p,
        volScalarField& voidfraction,
        volScalarField& Ksl,
        volVectorField& Us
    );
};

} // End namespace cfdDem
} // End namespace Foam

#endif
