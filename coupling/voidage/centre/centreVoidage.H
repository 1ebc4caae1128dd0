/*---------------------------------------------------------------------------*\
    cfdDem: centreVoidage  (voidage centre;)

    The whole particle volume to the cell holding its centre.  Right when the
    cells are several particle volumes (CFDEMcoupling asks V_cell/V_p >= 3).
\*---------------------------------------------------------------------------*/
#ifndef cfdDem_centreVoidage_H
#define cfdDem_centreVoidage_H

#include "voidageModel.H"

namespace Foam
{
namespace cfdDem
{

class centreVoidage : public voidageModel
{
public:
    TypeName("centre");

    centreVoidage(const dictionary& dict, const fvMesh& mesh) : voidageModel(dict, mesh) {}

    bool centreOnly() const override { return true; }

    void distribute
    (
        const particleCloud& P,
        const particleLocator& locate,
        scalarField& Vs,
        scalarField& found
    ) const override;
};

} // namespace cfdDem
} // namespace Foam

#endif
