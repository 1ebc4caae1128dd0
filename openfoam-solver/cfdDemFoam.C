/*---------------------------------------------------------------------------*\
Application
    cfdDemFoam

Description
    Gas phase of the CFD-DEM model: volume-averaged continuity (7) and
    porosity-weighted momentum (8) of an incompressible isothermal gas, with
    the particle-to-gas source F = Ksl (U - Us) taken semi-implicitly
    (Ksl U in the matrix).  PIMPLE/PISO pressure-velocity coupling.

    The particles are seen only through Foam::cfdDem::couplingModel, selected
    by `couplingModel` in constant/couplingProperties; `modelType A|B` there
    selects the form of eq. (8) (see README.md):
        B (default)  -grad p        ; the particles get eq. (9) as total force
        A            -eps grad p    ; drag eps*eq.(9), plus -V_p grad p on them

    Fields: U (interstitial velocity), p (kinematic pressure p/rho),
    phi (gas volume flux eps_f U_f.S), voidfraction, Ksl [kg/m3/s], Us.
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "pimpleControl.H"
#include "IFstream.H"
#include "couplingModel.H"
#include "checkedEntry.H"
#include "firstOverRanks.H"
#include "stopSignal.H"
#include "demEngine.h"
#include <fstream>
#include "profiling.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Volume-averaged incompressible gas solver of a CFD-DEM model"
        " (eqs. 7-8, Di Felice momentum exchange through a couplingModel)"
    );

    #include "postProcess.H"
    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "checkControlDict.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "checkDecomposition.H"
    #include "createControl.H"
    #include "createTimeControls.H"
    #include "createFields.H"
    #include "initContinuityErrs.H"

    // a coupled checkpoint (<time>/liggghts.restart) carries eps of its time: no reset
    bool firstStep = !isFile(runTime.globalPath()/runTime.timeName()/"liggghts.restart");

    cfdDem::stopSignal::install(Pstream::master(), runTime.timeName().c_str(), !firstStep);
    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        // each part of a step is an OpenFOAM profiling trigger: with `profiling
        // { active true; }` in system/controlDict, <time>/uniform/profiling holds its
        // calls and seconds on every rank (docs/performance.md); inactive, it costs nothing
        addProfiling(gasCourant, "cfdDemFoam::CourantNumber");
        #include "gasCourantNo.H"
        endProfiling(gasCourant);
        #include "setDeltaT.H"

        ++runTime;
        Info<< "Time = " << runTime.timeName() << nl << endl;

        // Particles over this step: eps, Ksl, Us from the last gas solution
        {
            addProfiling(particles, "cfdDemFoam::coupling (DEM, exchange, voidage, drag)");
            coupling->evolve(U, p, voidfraction, Ksl, Us);
        }
        #include "checkCouplingFields.H"

        if (firstStep)
        {
            // 0/voidfraction need not match the particles at the start:
            // the first step takes d(eps)/dt = 0 instead of a jump
            voidfraction.oldTime() == voidfraction;
            firstStep = false;
        }

        while (pimple.loop())
        {
            addProfiling(gasMomentum, "cfdDemFoam::momentum");
            #include "UEqn.H"
            endProfiling(gasMomentum);

            while (pimple.correct())
            {
                addProfiling(gasPressure, "cfdDemFoam::pressureCorrector");
                #include "pEqn.H"
            }
        }

        // no particle left (all left the domain): write this time and end here
        const bool ended = coupling->ended();
        // the last step is always a checkpoint, also when endTime is not a multiple of
        // writeInterval (a run can then be continued or extended from its end)
        const bool lastStep =
            runTime.value() + 0.5*runTime.deltaTValue() >= runTime.endTime().value();
        if (runTime.writeTime() || ended || lastStep)
        {
            pPa = rho*p;
        }
        // a time folder written again (a run continued from an earlier checkpoint over
        // later folders) must not hold an older particle state beside the new gas fields
        // until the new restart is complete
        if ((runTime.writeTime() || ended || lastStep) && Pstream::master())
        {
            rm(runTime.globalPath()/runTime.timeName()/"liggghts.restart");
        }
        if (ended)
        {
            runTime.writeAndEnd();
        }
        else if (lastStep && !runTime.writeTime())
        {
            runTime.writeNow();
        }
        else
        {
            runTime.write();
        }
        if (runTime.writeTime())
        {
            coupling->write();
            cfdDem::stopSignal::checkpointWritten(runTime.timeName().c_str());
        }

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}

// ************************************************************************* //
