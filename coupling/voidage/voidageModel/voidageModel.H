/*---------------------------------------------------------------------------*\
    cfdDem: voidageModel

    Solid volume per cell from the particles, for eps = 1 - Vs/V, eq. (7)-(8).
    Selected by `voidage` in constant/couplingProperties (centre | divided).

    A model distributes each particle's volume over the cells of this processor
    that it finds (the fraction found is returned per particle).  What no
    processor found (sub-volumes beyond a wall) goes to the cell holding the
    centre, so the solid volume on the mesh equals the particles' volume to
    round-off, walls included.
\*---------------------------------------------------------------------------*/
#ifndef cfdDem_voidageModel_H
#define cfdDem_voidageModel_H

#include "fvMesh.H"
#include "runTimeSelectionTables.H"
#include "particleCloud.H"
#include "particleLocator.H"
#include <functional>

namespace Foam
{
namespace cfdDem
{

class voidageModel
{
protected:
    const fvMesh& mesh_;

public:

    TypeName("voidageModel");

    declareRunTimeSelectionTable
    (
        autoPtr, voidageModel, dictionary,
        (const dictionary& dict, const fvMesh& mesh), (dict, mesh)
    );

    voidageModel(const dictionary&, const fvMesh& mesh) : mesh_(mesh) {}
    virtual ~voidageModel() = default;

    static autoPtr<voidageModel> New(const dictionary& dict, const fvMesh& mesh);

    //- Add to Vs [m3] the parts of each particle found on this processor;
    //  found[i] = fraction of particle i placed
    virtual void distribute
    (
        const particleCloud& P,
        const particleLocator& locate,
        scalarField& Vs,
        scalarField& found
    ) const = 0;

    //- True when found[] is 0 or 1 by the centre's cell alone
    virtual bool centreOnly() const { return false; }

    //- Solid volume per cell [m3], conserving the particles' volume; returns the
    //  number of particles that placed volume on this processor.  A distributed cloud
    //  (exchange manyToMany) sums the fractions found over the ranks that received
    //  each particle with sumFound (in place, per particle); every rank holding all
    //  particles (allreduce) sums them with a list reduction
    label solidVolume
    (
        const particleCloud& P,
        const particleLocator& locate,
        scalarField& Vs,
        const std::function<void(scalarField&)>& sumFound = nullptr
    ) const;
};

} // namespace cfdDem
} // namespace Foam

#endif
