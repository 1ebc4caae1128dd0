/*---------------------------------------------------------------------------*\
    cfdDem: dividedVoidage  (voidage divided;)

    For particles comparable to the cells: the sphere is cut into 29 parts of
    equal volume - a core ball and two shells of equal volume, each shell cut
    into 14 sectors (6 axis and 8 diagonal directions) - and each part's volume
    V_p/29 goes to the cell holding its sub-point (the core at the centre, a
    shell sector at the radius halving the shell's volume).  Parts beyond a
    wall go to the centre's cell (voidageModel::solidVolume).  On a lattice mesh
    the sub-points' cells come from their coordinates' lattice intervals, found
    once per distinct coordinate: the same cells as a look-up of each sub-point.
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
    // the sub-points' distinct coordinates per direction (9 of them) and, per sub-point,
    // the index of each of its coordinates among them: on a lattice a particle looks up
    // 3 x 9 intervals, not 29 x 3, and each sub-point's cell from its three
    static const label maxAxisValues = 16;
    List<scalar> axisValues_[3];
    List<FixedList<label, 3>> axisIndex_;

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
