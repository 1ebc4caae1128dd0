/*---------------------------------------------------------------------------*\
    cfdDem: particleAverages

    The time averages users compare with experiments, per cell, written with the
    gas fields at every write time (ParaView and OpenFOAM's sampling read them):

      solidFractionMean      <alpha_s> = (1/T) sum_t alpha_s dt, alpha_s the solid
                             fraction of the voidage model (centre or divided), before
                             any smoothing: what a probe of the cell's size would see
      particleVelocityMean   <U_p> = sum_t sum_p V_p v_p dt / sum_t sum_p V_p dt over
                             the particles whose centre is in the cell: the particle-
                             (volume-)averaged solids velocity, not the drag-weighted Us
      particleFractionMean   (1/T) sum_t sum_p V_p / V_c dt over those centres: the
                             weight of <U_p> (and, at cells >> d, <alpha_s> again)

    T runs from `averageFrom` (couplingProperties, [s], default 0) to the current
    time.  A continued run reads the three fields and T (cfdDemState:
    averagingTime) from its checkpoint and goes on as if uninterrupted.
\*---------------------------------------------------------------------------*/
#ifndef cfdDem_particleAverages_H
#define cfdDem_particleAverages_H

#include "volFields.H"
#include "particleCloud.H"

namespace Foam
{
namespace cfdDem
{

class particleAverages
{
    const fvMesh& mesh_;
    const scalar from_;                 // [s] averaging starts here
    scalar T_;                          // [s] averaged time so far

    volScalarField solidFraction_;      // <alpha_s>
    volVectorField particleVelocity_;   // <U_p>
    volScalarField particleFraction_;   // (1/T) sum_t sum_p V_p / V_c dt

    // the running sums: sum_t alpha_s dt, sum_t sum_p V_p dt, sum_t sum_p V_p v_p dt
    scalarField alphaT_, volumeT_;
    vectorField momentumT_;

    static IOobject io(const fvMesh& mesh, const word& name);

public:

    //- Averages from time `from`; T0 > 0: continue a run whose checkpoint (the
    //  current time) holds the fields averaged over T0
    particleAverages(const fvMesh& mesh, scalar from, scalar T0);

    scalar from() const { return from_; }
    scalar averagingTime() const { return T_; }

    //- Add one coupling interval of length dt ending at the current time: the
    //  solid volume per cell Vs (the voidage model's) and the located particles
    void add(const scalarField& Vs, const particleCloud& P, scalar dt);

    //- The mean fields from the running sums (add() does it at write times and the last
    //  step; an unscheduled write - the guard's last state, an emptied bed - calls it first)
    void update();
};

} // namespace cfdDem
} // namespace Foam

#endif
