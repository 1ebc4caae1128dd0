/*---------------------------------------------------------------------------*\
    cfdDem: couplingModel

    What the gas solver (cfdDemFoam) sees of the particles.  Once per CFD time
    step, before the gas equations are solved, evolve() advances the particle
    phase over that step and sets the three cell fields the volume-averaged gas
    equations need:

        voidfraction  eps  [-]           local gas volume fraction, eq. (7)-(8)
        Ksl                [kg/m3/s]     momentum exchange coefficient
        Us                 [m/s]         mean particle velocity

    so that the particle-to-gas source is F = Ksl (U - Us), taken
    semi-implicitly by the solver.  Which form of eq. (8) the coefficient
    belongs to (modelType A or B) is read by both sides from the same
    constant/couplingProperties.

    Selected at run time by the keyword `couplingModel` in
    constant/couplingProperties:
        prescribed            fields read from 0/ and held fixed (solver test bench)
        ...                   see the derived classes in coupling/
\*---------------------------------------------------------------------------*/

#ifndef cfdDem_couplingModel_H
#define cfdDem_couplingModel_H

#include "fvCFD.H"
#include "runTimeSelectionTables.H"

namespace Foam
{
namespace cfdDem
{

class couplingModel
{
protected:

    const dictionary& dict_;      // constant/couplingProperties
    const fvMesh& mesh_;

public:

    TypeName("couplingModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        couplingModel,
        dictionary,
        (const dictionary& dict, const fvMesh& mesh),
        (dict, mesh)
    );

    couplingModel(const dictionary& dict, const fvMesh& mesh);

    //- Select from couplingProperties' `couplingModel` entry
    static autoPtr<couplingModel> New(const dictionary& dict, const fvMesh& mesh);

    //- True for a keyword of a CFDEMcoupling couplingProperties that no model
    //  here reads (voidFractionModel, twoWayMPIProps, ...); such a file is
    //  converted by `cfddem import-cfdem <case>` (tools/cfddem/case/import_cfdem.py)
    static bool cfdemKey(const word& key);

    virtual ~couplingModel() = default;

    //- Advance the particle phase over the current CFD step and set
    //  eps, Ksl and Us from it.  U is the interstitial gas velocity, p the
    //  kinematic pressure (p/rho) of the last solution.
    virtual void evolve
    (
        const volVectorField& U,
        const volScalarField& p,
        volScalarField& voidfraction,
        volScalarField& Ksl,
        volVectorField& Us
    ) = 0;

    //- Write the particle side's state when the gas fields are written
    virtual void write() const {}

    //- True when the particle phase actually moves (not a fixed bed)
    virtual bool moving() const { return false; }

    //- True when the run has nothing left to do (every particle has left the
    //  domain): the solver writes this time and ends
    virtual bool ended() const { return false; }
};

} // End namespace cfdDem
} // End namespace Foam

#endif
