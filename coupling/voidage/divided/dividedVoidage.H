/*---------------------------------------------------------------------------*\
    cfdDem: dividedVoidage  (voidage divided;)

    For particles comparable to the cells: the sphere is cut into 29 parts of
    equal volume - a core ball and two shells of equal volume, each shell cut
    into 14 sectors (6 axis and 8 diagonal directions) - and each part's volume
    V_p/29 goes to the cell holding its sub-point (the core at the centre, a
    shell sector at the radius halving the shell's volume).  Parts beyond a
    wall go to the centre's cell (voidageModel::solidVolume).
\*---------------------------------------------------------------------------*/
#ifndef cfdDem_dividedVoidage_H
#define cfdDem_dividedVoidage_H

#include "voidageModel.H"

namespace Foam
{
namespace cfdDem
{

class dividedVoidage : public voidageModel
{
    List<vector> offsets_;          // sub-points for a unit radius
    scalar weight_;                 // volume fraction of each part
    scalar reach_;                  // largest sub-point coordinate offset, in radii

public:
    TypeName("divided");

    dividedVoidage(const dictionary& dict, const fvMesh& mesh);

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
