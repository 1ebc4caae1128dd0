// Start-up checks in the spirit of CFDEMcoupling's: each prints its numbers.
#include "liggghtsCoupling.H"
#include "demEngine.h"

// OpenFOAM v1912's GAMG gathering its coarsest level on one rank (processorAgglomerator)
// while coarsening more than one level at once (mergeLevels > 1) stops in the first
// pressure solve ("Attempt to cast type processor to type GAMGInterface", or a segmentation
// fault) when a rank holds few cells. Measured with OpenFOAM's icoFoam on 2 x 2 x n cells a
// rank (tests/solver/test_gamg_limit.py): 300 cells with nCellsInCoarsestLevel 10 and 600
// with 20 fail; 400 with 10 and 800 with 20 run.
// Refused below 40 x nCellsInCoarsestLevel cells on any rank, naming the file and the fix.
void Foam::cfdDem::liggghtsCoupling::pressureSolverCheck() const
{
    if (!Pstream::parRun()) return;
    label cellsMin = mesh_.nCells();
    reduce(cellsMin, minOp<label>());
    const dictionary& solvers = mesh_.solutionDict().subDict("solvers");
    for (const word name : {"p", "pFinal"})
    {
        const dictionary* d = solvers.findDict(name);
        if (!d || d->getOrDefault<word>("solver", "") != "GAMG") continue;
        if (!d->found("processorAgglomerator") || d->getOrDefault<label>("mergeLevels", 1) <= 1) continue;
        const label coarsest = d->getOrDefault<label>("nCellsInCoarsestLevel", 10);
        if (cellsMin >= 40*coarsest) continue;
        FatalIOErrorInFunction(*d)
            << "solvers." << name << ": GAMG with processorAgglomerator "
            << d->get<word>("processorAgglomerator") << " and mergeLevels "
            << d->get<label>("mergeLevels") << " stops OpenFOAM v1912 in the first pressure solve"
            << " when a rank holds fewer than about 40 x nCellsInCoarsestLevel = " << 40*coarsest
            << " cells; this decomposition gives a rank " << cellsMin << " cells. Remove"
            << " processorAgglomerator (or mergeLevels) from system/fvSolution, or run on fewer ranks"
            << exit(FatalIOError);
    }
}

bool Foam::cfdDem::liggghtsCoupling::startupChecks(const volVectorField& U) const
{
    const scalar dt = mesh_.time().deltaTValue();
    const scalar muF = rhoF_*nuF_;

    scalar rMin = GREAT, rMax = 0, vMax = 0;
    for (label i = 0; i < P_.n; ++i)
    {
        if (P_.r[i] <= 0) continue;
        rMin = min(rMin, P_.r[i]);
        rMax = max(rMax, P_.r[i]);
        vMax = max(vMax, mag(P_.velocity(i)));
    }
    // exchange manyToMany: each rank holds its own particles
    reduce(rMin, minOp<scalar>());
    reduce(rMax, maxOp<scalar>());
    reduce(vMax, maxOp<scalar>());
    balanceReport();
    if (rMax <= 0)
    {
        Info<< "cfdDem check: no particles yet: the particle checks run at the first coupling"
            << " with particles" << nl;
        return false;
    }
    double rhoLo = 0, rhoHi = 0;
    dem_->densityRange(rhoLo, rhoHi);

    const scalar VcMin = gMin(mesh_.V());
    const scalar VpMax = 4.0/3.0*constant::mathematical::pi*pow3(rMax);

    // 1. coupling time against the (Stokes) particle relaxation time
    const scalar tau = rhoLo*sqr(2*rMin)/(18*muF);
    const scalar ratio = dt/tau;
    Info<< "cfdDem check: coupling time " << dt << " s / particle relaxation time "
        << tau << " s = " << ratio << " (limit 0.005)" << nl;
    if (ratio > 1 && !dem_->implicitForce())
    {
        FatalErrorInFunction
            << "coupling time " << dt << " s (couplingInterval " << couplingInterval_
            << " of constant/couplingProperties x the DEM time step) exceeds the particle"
            << " relaxation time " << tau << " s with the explicit couple/cfd/force of the DEM"
            << " script " << demScript_ << ": reduce couplingInterval or use"
            << " couple/cfd/force/implicit there" << exit(FatalError);
    }
    else if (ratio > 0.005)
    {
        WarningInFunction << "coupling time / relaxation time " << ratio << " > 0.005" << endl;
    }

    // 2. fluid CFL per direction: the largest velocity component over the smallest cell
    //    extent in that direction (cbrt(V) would hide a flat cell: 2 x 10 x 2 mm)
    vector Umax(Zero);
    for (const vector& u : U.primitiveField()) Umax = max(Umax, cmptMag(u));
    forAll(U.boundaryField(), patchi)
    {
        for (const vector& u : U.boundaryField()[patchi]) Umax = max(Umax, cmptMag(u));
    }
    reduce(Umax, maxOp<vector>());
    vector dxCell(GREAT, GREAT, GREAT);
    const pointField& pts = mesh_.points();
    forAll(mesh_.cells(), celli)
    {
        const boundBox cb(pts, mesh_.cellPoints()[celli], false);
        dxCell = min(dxCell, cb.span());
    }
    reduce(dxCell, minOp<vector>());
    const vector CoDir(Umax.x()*dt/dxCell.x(), Umax.y()*dt/dxCell.y(), Umax.z()*dt/dxCell.z());
    const scalar CoF = cmptMax(CoDir);
    Info<< "cfdDem check: fluid CFL per direction (x y z) " << CoDir << ": velocity " << Umax
        << " m/s x " << dt << " s / smallest cell extent " << dxCell << " m (limit 1)" << nl;
    if (CoF > 1) WarningInFunction << "fluid CFL " << CoF << " > 1" << endl;

    // 3. particle CFL
    const scalar CoP = vMax*dt/cmptMin(dxCell);
    Info<< "cfdDem check: particle CFL " << vMax << " m/s x " << dt << " s / smallest cell extent " << cmptMin(dxCell)
        << " m = " << CoP << " (limit 1)" << nl;
    if (CoP > 1) WarningInFunction << "particle CFL " << CoP << " > 1" << endl;

    // 4. cell volume against particle volume
    const scalar VR = VcMin/VpMax;
    Info<< "cfdDem check: smallest cell volume " << VcMin << " m3 / largest particle volume "
        << VpMax << " m3 = " << VR << " (limit 3 for voidage centre)" << nl;
    if (voidage_->centreOnly())
    {
        if (VR < 1)
        {
            FatalIOErrorInFunction(dict_)
                << "Entry 'voidage' centre: cells (" << VcMin << " m3) smaller than a particle ("
                << VpMax << " m3); use voidage divided or coarser cells" << exit(FatalIOError);
        }
        if (VR < 3) WarningInFunction << "cell/particle volume " << VR << " < 3: consider voidage divided" << endl;
    }
    else if (VR < 1)
    {
        WarningInFunction << "cell/particle volume " << VR << " < 1: sub-points are coarse" << endl;
    }

    // 5. the drag a particle sees: cell values jump at the faces (the bed layers there)
    const scalar cellOverD = cmptMax(dxCell)/(2*rMax);
    if (smoothing_->active())
    {
        Info<< "cfdDem check: smoothingLength " << smoothingLength_ << " m = "
            << smoothingLength_/(2*rMax) << " particle diameters, cells up to " << cellOverD
            << " diameters" << nl;
    }
    else
    {
        Info<< "cfdDem check: drag from cell values (smoothingLength 0) on cells of up to "
            << cellOverD << " particle diameters: the bed's time-averaged structure may show"
            << " the cell faces (docs/mesh-independence); smoothingLength " << 2*rMax
            << " (one diameter) with particleVoidage and interpolation cellPoint removes it" << nl;
    }
    return true;
}

void Foam::cfdDem::liggghtsCoupling::balanceReport() const
{
    // each rank's share: the DEM's atoms, the CFD's cells, the particles it located
    // (owns) and received (manyToMany: with the halo; allreduce: all of them)
    label located = 0;
    for (label i = 0; i < P_.n; ++i) located += P_.cell[i] >= 0;
    const scalar mine[4] = {scalar(dem_->nLocal()), scalar(mesh_.nCells()), scalar(located), scalar(P_.n)};
    const char* what[4] = {"DEM particles", "CFD cells", "particles located", "particles received"};
    Info<< "cfdDem check: balance over " << Pstream::nProcs() << " rank(s), min / mean / max:";
    for (int k = 0; k < 4; ++k)
    {
        const scalar lo = returnReduce(mine[k], minOp<scalar>());
        const scalar hi = returnReduce(mine[k], maxOp<scalar>());
        const scalar mean = returnReduce(mine[k], sumOp<scalar>())/Pstream::nProcs();
        Info<< (k ? "," : "") << ' ' << what[k] << ' ' << lo << " / " << mean << " / " << hi;
    }
    Info<< nl;

    // manyToMany: a particle whose centre is in its own DEM rank's cells does not travel.
    // The same grid in LIGGGHTS' processors line and in decomposeParDict's simple n ( )
    // cuts at the same planes, but numbers the ranks alike only when one direction is cut:
    // LIGGGHTS numbers a grid's ranks z fastest (MPI's Cartesian order), OpenFOAM's simple
    // x fastest, unless the processors line says 'map xyz'
    const label here = demOwnedHere();
    if (here < 0 || !Pstream::parRun()) return;
    label owned = 0;
    for (const int e : ownerEntry_) owned += e >= 0;
    const scalar total = returnReduce(scalar(owned), sumOp<scalar>());
    if (total <= 0) return;
    const scalar share = returnReduce(scalar(here), sumOp<scalar>())/total;
    const scalar percent = std::round(1000*share)/10;     // one decimal
    Info<< "cfdDem check: " << percent << " % of the particles have their centre in their"
        << " own DEM rank's cells (the rest go to another rank and back every coupling)" << nl;
    if (share < 0.8)
    {
        WarningInFunction
            << "only " << percent << " % of the particles are in the cells of their own DEM"
            << " rank: the DEM's processors grid and system/decomposeParDict do not match."
            << " Give both the same grid (processors Px Py Pz map xyz in the DEM script, method"
            << " simple with n (Px Py Pz)): without 'map xyz' LIGGGHTS numbers the ranks z"
            << " fastest and OpenFOAM x fastest, so with two or three directions cut the same"
            << " grid gives many particles' cells to another rank. (A manual or irregular"
            << " decomposition matches no grid: there the share is what it costs.)" << endl;
    }
}
