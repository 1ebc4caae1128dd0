#include "liggghtsCoupling.H"
#include "demEngine.h"
#include "particleExchange.h"
#include "addToRunTimeSelectionTable.H"
#include "volPointInterpolation.H"
#include "pointFields.H"
#include "fvcGrad.H"
#include "particlePressureGradient.H"
#include "uniformDimensionedFields.H"
#include "fvcReconstruct.H"
#include "FlatOutput.H"
#include "checkedEntry.H"
#include "OFstream.H"
#include "IFstream.H"
#include <stdexcept>
#include <algorithm>

namespace Foam
{
namespace cfdDem
{
    defineTypeNameAndDebug(liggghtsCoupling, 0);
    addToRunTimeSelectionTable(couplingModel, liggghtsCoupling, dictionary);
}
}

namespace
{
    using steadyClock = std::chrono::steady_clock;
    Foam::scalar seconds(steadyClock::time_point a, steadyClock::time_point b)
    {
        return std::chrono::duration<double>(b - a).count();
    }
}

// * * * * * * * * * * * * * * * * Settings  * * * * * * * * * * * * * * * //

void Foam::cfdDem::liggghtsCoupling::readSettings()
{
    const dictionary& d = dict_;

    // Every entry of constant/couplingProperties anyone reads: this model (see
    // coupling/README.md) and the gas solver (openfoam-solver/createFields.H:
    // modelType; couplingModel::New: couplingModel).  Anything else is a typo
    // (couplingIntervall) that would silently fall back to a default.
    static const wordList modelKeys
    {
        "demScript", "couplingInterval", "voidage", "drag", "modelType",
        "alphaMin", "interpolation", "gasFeedback", "demLog", "demScreen",
        "gasVelocity", "guard", "allowDemOutsideMesh", "allowDemInsideMesh",
        "smoothingLength", "particleVoidage", "averageFrom", "exchange"
    };
    static const wordList solverKeys{"couplingModel", "modelType"};
    for (const entry& e : d)
    {
        if (!modelKeys.found(e.keyword()) && !solverKeys.found(e.keyword()))
        {
            FatalIOErrorInFunction(d)
                << "Unknown entry '" << e.keyword() << "' in " << d.name()
                << " (couplingModel liggghts); known entries: "
                << flatOutput(modelKeys) << " and, for the solver, " << flatOutput(solverKeys)
                << (cfdemKey(e.keyword())
                    ? ". This looks like a CFDEMcoupling couplingProperties: convert it"
                      " with `cfddem import-cfdem <case>`"
                    : "")
                << exit(FatalIOError);
        }
    }

    demScript_ = d.get<fileName>("demScript");
    couplingInterval_ = checkedEntry<label>(d, "couplingInterval", [](label n){ return n >= 1; }, "a whole number >= 1 (DEM steps per CFD step)");

    const word mt(d.getOrDefault<word>("modelType", "B"));
    if (mt == "A") modelType_ = form::A;
    else if (mt == "B") modelType_ = form::B;
    else
    {
        FatalIOErrorInFunction(d)
            << "Entry 'modelType' must be A or B, not '" << mt << "'" << exit(FatalIOError);
    }

    alphaMin_ = checkedEntry<scalar>(d, "alphaMin", 0.3, [](scalar a){ return a > 0 && a < 1; }, "in (0, 1): the smallest voidage the drag sees");

    const word interp(d.getOrDefault<word>("interpolation", "cell"));
    if (interp == "cell") interpolation_ = interpolationType::cell;
    else if (interp == "cellPoint") interpolation_ = interpolationType::cellPoint;
    else
    {
        FatalIOErrorInFunction(d)
            << "Entry 'interpolation' must be cell or cellPoint, not '" << interp << "'"
            << exit(FatalIOError);
    }
    gasFeedback_ = d.getOrDefault<Switch>("gasFeedback", true);

    const word pv(d.getOrDefault<word>("particleVoidage", "cell"));
    if (pv == "cell") epsAtParticle_ = false;
    else if (pv == "cellPoint") epsAtParticle_ = true;
    else
    {
        FatalIOErrorInFunction(d)
            << "Entry 'particleVoidage' must be cell (the voidage of the particle's cell) or cellPoint "
            << "(interpolated to the particle's position), not '" << pv << "'" << exit(FatalIOError);
    }
    smoothingLength_ = checkedEntry<scalar>(d, "smoothingLength", 0, [](scalar l){ return l >= 0; }, ">= 0 [m] (0: no smoothing)");
    averageFrom_ = checkedEntry<scalar>(d, "averageFrom", 0, [](scalar t){ return t >= 0; }, ">= 0 (a gas time [s])");

    const word ex(d.getOrDefault<word>("exchange", "manyToMany"));
    if (ex == "manyToMany") exchangeType_ = exchangeType::manyToMany;
    else if (ex == "allreduce") exchangeType_ = exchangeType::allreduce;
    else
    {
        FatalIOErrorInFunction(d)
            << "Entry 'exchange' in " << d.name() << " must be manyToMany (each particle to the"
            << " ranks whose sub-mesh it reaches) or allreduce (every particle to every rank),"
            << " not '" << ex << "'" << exit(FatalIOError);
    }

    const word gv(d.getOrDefault<word>("gasVelocity", "phi"));
    if (gv == "phi") fluxVelocity_ = true;
    else if (gv == "U") fluxVelocity_ = false;
    else
    {
        FatalIOErrorInFunction(d)
            << "Entry 'gasVelocity' must be phi (reconstruct(phi)/eps) or U (the cell-centre U), not '"
            << gv << "'" << exit(FatalIOError);
    }

    // the gas, as the solver reads it
    IOdictionary transport
    (
        IOobject("transportProperties", mesh_.time().constant(), mesh_,
                 IOobject::MUST_READ, IOobject::NO_WRITE, false)
    );
    rhoF_ = cfdDem::dimensionedEntry(transport, "rho", dimDensity).value();
    nuF_ = cfdDem::dimensionedEntry(transport, "nu", dimViscosity).value();
    if (!(rhoF_ > 0) || !(nuF_ > 0))
    {
        FatalIOErrorInFunction(transport)
            << "rho and nu must be positive (rho " << rhoF_ << ", nu " << nuF_ << ")"
            << exit(FatalIOError);
    }
}

// * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::cfdDem::liggghtsCoupling::liggghtsCoupling(const dictionary& dict, const fvMesh& mesh)
:
    couplingModel(dict, mesh),
    locate_(mesh),
    guard_(dict, mesh)
{
    readSettings();
    pressureSolverCheck();
    smoothing_.reset(new diffusionSmoothing(mesh, smoothingLength_));
    voidage_ = voidageModel::New(dict, mesh);
    drag_ = dragModel::New(dict, rhoF_, rhoF_*nuF_);

    const fileName script
    (
        demScript_.isAbsolute() ? demScript_ : mesh.time().globalPath()/demScript_
    );
    Info<< "cfdDem: LIGGGHTS in-process on " << Pstream::nProcs()
        << " rank(s), script " << script << nl
        << "    voidage " << voidage_->type() << ", drag " << dict.getOrDefault<word>("drag", "DiFelice")
        << ", modelType " << (modelType_ == form::A ? "A" : "B")
        << ", alphaMin " << alphaMin_
        << ", interpolation " << (interpolation_ == interpolationType::cell ? "cell" : "cellPoint")
        << ", gasVelocity " << (fluxVelocity_ ? "phi" : "U")
        << ", gasFeedback " << (gasFeedback_ ? "true" : "false (one-way)") << nl
        << "    particleVoidage " << (epsAtParticle_ ? "cellPoint" : "cell") << ", smoothingLength "
        << smoothingLength_ << " m"
        << (smoothing_->active() ? " (" + std::to_string(smoothing_->steps()) + " diffusion steps)" : std::string(" (off)")).c_str()
        << ", exchange " << (exchangeType_ == exchangeType::manyToMany ? "manyToMany" : "allreduce")
        << nl;

    const fileName demLog(dict.getOrDefault<fileName>("demLog", "log.liggghts"));
    Info<< "    LIGGGHTS output and errors: " << demLog << nl;
    // a `log` command in the script (every CFDEMcoupling tutorial has one) takes LIGGGHTS'
    // output away from demLog, where the coupling looks for an error's text and command
    {
        const std::string logLine(::cfdDemLiggghts::demEngine::logCommand(script));
        if (!logLine.empty())
        {
            WarningInFunction
                << logLine.c_str() << ": this `log` command sends LIGGGHTS' output to another file"
                << " than demLog " << demLog << ", so a LIGGGHTS error is reported without its"
                << " command; remove it (demLog in constant/couplingProperties names the log)" << endl;
        }
    }
    // restart: a checkpoint is <time>/ with the gas fields, cfdDemState and liggghts.restart
    // (written last, renamed into place): the script gets cfdDemRestart 1 and cfdDemRestartFile
    const fileName restart(restartFile(mesh.time().timeName()));
    dictionary state;
    if (!checkStartTime(dict, script, state))
    {
        // the checkpoint has no particle left: the run ended there, nothing to continue
        ended_ = true;
        const_cast<Time&>(mesh.time()).setEndTime(mesh.time().value());
        return;
    }
    const bool fromCheckpoint = mesh.time().value() > 0;
    if (fromCheckpoint) Info<< "    restart from checkpoint " << restart << nl;
    const std::vector<std::string> preamble
    {
        "variable cfdDemRestart equal " + std::string(fromCheckpoint ? "1" : "0"),
        "variable cfdDemRestartFile string " + std::string(fromCheckpoint ? restart : fileName("none"))
    };
    try
    {
        dem_.reset
        (
            new ::cfdDemLiggghts::demEngine
            (
                script,
                demLog,
                dict.getOrDefault<Switch>("demScreen", false),
                preamble
            )
        );
    }
    catch (const ::cfdDemLiggghts::launchError& e)
    {
        FatalErrorInFunction << e.what() << exit(FatalError);
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'demScript': " << e.what() << exit(FatalIOError);
    }
    if (fromCheckpoint) checkRestartStep(dict, script, state);
    averages_.reset(new particleAverages(mesh, averageFrom_, fromCheckpoint ? state.getOrDefault<scalar>("averagingTime", 0) : 0));
    // (a Foam string would be written quoted: the parts one by one)
    Info<< "    time averages (solidFractionMean, particleVelocityMean) from t = " << averageFrom_ << " s";
    if (averages_->averagingTime() > 0) Info<< ", continued after " << averages_->averagingTime() << " s";
    Info<< nl;
    // the forces of the last exchange came with the restart: the first DEM interval uses
    // them, as the uninterrupted run does
    restarted_ = fromCheckpoint && dem_->couplingForcesSet();
    fromCheckpoint_ = fromCheckpoint;
    if (exchangeType_ == exchangeType::manyToMany)
    {
        // the processor map: every rank's box of cells (slightly grown, as locate's)
        const treeBoundBox& b = locate_.bounds();
        const double lo[3] = {b.min().x(), b.min().y(), b.min().z()};
        const double hi[3] = {b.max().x(), b.max().y(), b.max().z()};
        router_.reset(new ::cfdDemExchange::particleExchange(dem_->comm(), lo, hi));
    }
    demStep0_ = dem_->step();
    startTimeName_ = mesh.time().timeName();
    if (restarted_) dem_->resumeFromCheckpoint();
    if (fromCheckpoint)
    {
        Info<< "    coupling forces " << (restarted_ ? "restored from the checkpoint" : "not in the checkpoint: recomputed") << nl;
    }
    Info<< "    Mikami plugin version " << ::cfdDemLiggghts::demEngine::mikamiPluginVersion()
        << ", DEM force fix " << (dem_->implicitForce() ? "couple/cfd/force/implicit" : "couple/cfd/force")
        << nl;

    // CFD step = DEM dt x couplingInterval
    const scalar dtDem = dem_->timeStep();
    const scalar dtCfd = mesh.time().deltaTValue();
    if (mag(dtDem*couplingInterval_ - dtCfd) > 1e-9*dtCfd)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'couplingInterval' " << couplingInterval_ << ": DEM time step "
            << dtDem << " s x " << couplingInterval_ << " = " << dtDem*couplingInterval_
            << " s differs from the CFD deltaT " << dtCfd << " s (system/controlDict)"
            << exit(FatalIOError);
    }
    if (dem_->coupleEvery() < 0)
    {
        WarningInFunction
            << "no 'fix ... couple/cfd couple_every N mpi' line found in " << script << endl;
    }
    else if (dem_->coupleEvery() != couplingInterval_)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'couplingInterval' " << couplingInterval_
            << " differs from couple_every " << dem_->coupleEvery()
            << " of fix couple/cfd in " << script << exit(FatalIOError);
    }
    // the DEM domain must be the CFD mesh's box: particles beyond the mesh get no gas force,
    // and where the mesh reaches beyond the DEM walls the gas bypasses the bed
    {
        double lo[3], hi[3];
        dem_->box(lo, hi);
        const boundBox& bb = mesh.bounds();
        const scalar tol = 1e-9*mag(bb.span());
        bool inside = true, fills = true;
        for (direction d = 0; d < 3; ++d)
        {
            inside = inside && lo[d] >= bb.min()[d] - tol && hi[d] <= bb.max()[d] + tol;
            fills = fills && lo[d] <= bb.min()[d] + tol && hi[d] >= bb.max()[d] - tol;
        }
        const auto domain = [&]()
        {
            OStringStream os;
            os << "(" << lo[0] << " " << lo[1] << " " << lo[2] << ") (" << hi[0] << " " << hi[1]
               << " " << hi[2] << ")";
            return os.str();
        };
        allowDemOutsideMesh_ = dict.getOrDefault<Switch>("allowDemOutsideMesh", false);
        if (!inside && allowDemOutsideMesh_)
        {
            WarningInFunction
                << "the DEM domain " << domain().c_str() << " of " << script << " reaches beyond the CFD mesh " << bb
                << " (allowDemOutsideMesh true): particles there get no gas force" << endl;
        }
        else if (!inside)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'demScript': the DEM domain " << domain().c_str() << " of " << script
                << " is not inside the CFD mesh " << bb << " (constant/polyMesh);"
                << " set allowDemOutsideMesh true if that is meant"
                << exit(FatalIOError);
        }
        if (!fills && dict.getOrDefault<Switch>("allowDemInsideMesh", false))
        {
            WarningInFunction
                << "the DEM domain " << domain().c_str() << " of " << script << " is smaller than the CFD mesh " << bb
                << " (allowDemInsideMesh true): the gas flows past the particles' walls" << endl;
        }
        else if (!fills)
        {
            FatalIOErrorInFunction(dict)
                << "Entry 'demScript': the DEM domain " << domain().c_str() << " of " << script
                << " does not fill the CFD mesh " << bb << " (constant/polyMesh): the gas would"
                << " bypass the bed between the DEM walls and the mesh's. Make the DEM box"
                << " (create_box / read_restart) and the mesh the same, or set allowDemInsideMesh"
                << " true if that is meant"
                << exit(FatalIOError);
        }
    }
    if (mesh.time().controlDict().getOrDefault<Switch>("adjustTimeStep", false))
    {
        FatalIOErrorInFunction(mesh.time().controlDict())
            << "adjustTimeStep must be off: the CFD step is DEM dt x couplingInterval"
            << exit(FatalIOError);
    }
}

bool Foam::cfdDem::liggghtsCoupling::checkStartTime
(
    const dictionary& dict,
    const fileName& script,
    dictionary& state
) const
{
    const Time& time = mesh_.time();
    const word t(time.timeName());
    const fileName restart(restartFile(t));
    const fileName stateName(stateFile(t));
    if (time.value() <= 0)
    {
        // a fresh start: say now if this script's checkpoints cannot be continued
        if (!::cfdDemLiggghts::demEngine::readsCheckpoint(script))
        {
            WarningInFunction
                << "the DEM script " << script << " does not read the checkpoint the coupling"
                << " gives it (no cfdDemRestartFile in it): this run's checkpoints can be"
                << " inspected but not continued (a continued run is refused). To make them"
                << " continuable, read the state as"
                << nl << "    if \"${cfdDemRestart} == 1\" then \"read_restart ${cfdDemRestartFile}\""
                << " else \"<the initial state: read_restart or create_box ...>\"" << endl;
        }
        return true;
    }
    // the latest checkpoint before this start time whose LIGGGHTS restart is complete
    const auto lastComplete = [&]()
    {
        instantList complete;
        for (const instant& i : Time::findTimes(time.globalPath()))
        {
            if (i.value() > 0 && i.value() < time.value() && isFile(restartFile(i.name()))) complete.append(i);
        }
        return complete.size() ? word(complete.last().name()) : word("none: start from 0");
    };
    if (isFile(restart + ".tmp"))
    {
        FatalIOErrorInFunction(dict)
            << "start time " << t << " has an incomplete LIGGGHTS restart "
            << fileName(restart + ".tmp").c_str() << " (run killed while writing it): start from the previous time folder"
            << " with a complete one (" << lastComplete() << ")"
            << " (the cases' Allrun --continue does this)"
            << exit(FatalIOError);
    }
    if (isFile(stateName))
    {
        IFstream is(stateName);
        state = dictionary(is);
    }
    if (!isFile(restart))
    {
        if (state.getOrDefault<label>("particles", -1) == 0)
        {
            Info<< "cfdDem: all particles left the domain at t = "
                << Time::timeName(state.getOrDefault<scalar>("bedEmptiedAt", time.value()))
                << " s: checkpoint " << t << "/ holds the gas only; nothing to continue, stopping" << nl;
            return false;
        }
        // the gas would go on from t while the particles started again from the script's
        // initial state (a killed run's half-written time folder, or a copied one)
        FatalIOErrorInFunction(time.controlDict())
            << "start time " << t << " (startFrom in system/controlDict) is no checkpoint: "
            << restart << " is missing (a run killed while writing time " << t << ", or gas fields"
            << " without particles). Starting there would restart the particles from the DEM script's"
            << " initial state under the gas of time " << t << ". Continue from the last complete"
            << " checkpoint (" << lastComplete()
            << ") after moving " << (Pstream::parRun() ? "processor*/" + t + "/ (and " + t + "/)" : t + "/").c_str()
            << " aside, or start from 0"
            << " (the cases' Allrun --continue does this)"
            << exit(FatalIOError);
    }
    return true;
}

void Foam::cfdDem::liggghtsCoupling::checkRestartStep
(
    const dictionary& dict,
    const fileName& script,
    const dictionary& state
) const
{
    const word t(mesh_.time().timeName());
    if (!state.found("demStep"))
    {
        WarningInFunction
            << "checkpoint " << t << "/ has no " << stateFile(t).name() << " (written by an older"
            << " build): cannot check that the DEM script continued the checkpoint's particles" << endl;
        return;
    }
    const long expected = long(state.get<label>("demStep"));
    if (dem_->step() != expected)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'demScript': the DEM script " << script << " is at DEM step " << dem_->step()
            << " after it ran, but the checkpoint " << restartFile(t) << " was written at DEM step "
            << expected << ": the script did not read the checkpoint, so the particles would not"
            << " continue with the gas of time " << t << "." << nl
            << "    Read it when the coupling gives one (cfdDemRestart 1, cfdDemRestartFile), as the"
            << " cases' DEM/in.fluidize does:" << nl
            << "    if \"${cfdDemRestart} == 1\" then \"read_restart ${cfdDemRestartFile}\""
            << " else \"read_restart <initial state>\""
            << exit(FatalIOError);
    }
    Info<< "    DEM step " << expected << " of the checkpoint continued" << nl;
}

Foam::fileName Foam::cfdDem::liggghtsCoupling::stateFile(const word& timeName) const
{
    return mesh_.time().globalPath()/timeName/"cfdDemState";
}

Foam::label Foam::cfdDem::liggghtsCoupling::nParticles() const
{
    return nLive_;
}

Foam::cfdDem::liggghtsCoupling::~liggghtsCoupling()
{
    if (started_)
    {
        const scalar total = seconds(wallStart_, steadyClock::now());
        Info<< "cfdDem timing [s]: total " << total
            << " dem " << time_.dem << " exchange " << time_.exchange
            << " locate " << time_.locate << " voidage " << time_.voidage
            << " force " << time_.force << " cfd " << time_.cfd
            << " couplings " << nCouplings_ << " particles "
            << (exchangeType_ == exchangeType::manyToMany ? nLive_ : P_.n)
            << " demSteps " << nCouplings_*couplingInterval_
            << " guard " << time_.guard << nl;
        reportExchange();
    }
    dem_.reset();
}

// * * * * * * * * * * * * * * * * Exchange  * * * * * * * * * * * * * * * //

void Foam::cfdDem::liggghtsCoupling::locateParticles()
{
    const label n = P_.n;
    seed_.resize(n, -1);
    P_.cell.resize(n);
    for (label i = 0; i < n; ++i)
    {
        P_.cell[i] = P_.r[i] > 0 ? locate_.find(P_.position(i), seed_[i]) : -1;
        seed_[i] = P_.cell[i];
    }

    // one owner per particle: the lowest rank that holds its centre
    labelList owner(n, labelMax);
    forAll(owner, i)
    {
        if (P_.cell[i] >= 0) owner[i] = Pstream::myProcNo();
    }
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(owner, minEqOp<label>());
        Pstream::listCombineScatter(owner);
        forAll(owner, i)
        {
            if (P_.cell[i] >= 0 && owner[i] != Pstream::myProcNo()) P_.cell[i] = -1;
        }
    }

    labelList lost;
    forAll(owner, i)
    {
        if (owner[i] == labelMax && P_.r[i] > 0) lost.append(i + 1);
    }
    reportLost(lost.size(), lost);
}

void Foam::cfdDem::liggghtsCoupling::particleChecks(const volVectorField& U)
{
    particleChecksDone_ = startupChecks(U);
    if (particleChecksDone_) checkParticlesInMesh();
    double rhoHi = 0;
    dem_->densityRange(rhoParticle_, rhoHi);    // the guard's particle density
}

void Foam::cfdDem::liggghtsCoupling::checkParticlesInMesh() const
{
    // particles of a new run inside the DEM box but outside a mesh that is not a box (a
    // hole, a curved wall) would get no gas force and no volume for the whole run; a run
    // continued from a checkpoint keeps the particles that left the mesh on its way
    if (nLost_ > 0 && !allowDemOutsideMesh_ && !fromCheckpoint_)
    {
        FatalErrorInFunction
            << nLost_ << " particle(s) are outside the CFD mesh at their first coupling"
            << " (ids in the warning above): they would get no gas force and no volume;"
            << " move them into the mesh, or set allowDemOutsideMesh true in"
            << " constant/couplingProperties if that is meant" << exit(FatalError);
    }
}

void Foam::cfdDem::liggghtsCoupling::reportLost(label nLost, const labelList& ids)
{
    if (nLost != nLost_)
    {
        WarningInFunction
            << nLost << " particle(s) outside the CFD mesh at t = "
            << mesh_.time().timeName() << " (they get no fluid force and no volume); ids "
            << SubList<label>(ids, min(ids.size(), label(10))) << endl;
    }
    nLost_ = nLost;
}

void Foam::cfdDem::liggghtsCoupling::exchange
(
    const volVectorField& U,
    const volScalarField& p,
    volScalarField& voidfraction,
    volScalarField& Ksl,
    volVectorField& Us
)
{
    auto t0 = steadyClock::now();
    const bool manyToMany = exchangeType_ == exchangeType::manyToMany;
    if (manyToMany)
    {
        receiveParticles();
    }
    else
    {
        P_.n = dem_->gather(P_.x, P_.v, P_.r);
        nLive_ = std::count_if(P_.r.begin(), P_.r.begin() + P_.n, [](double r){ return r > 0; });
    }
    const label n = P_.n;
    hadParticles_ = hadParticles_ || nLive_ > 0;
    // a NaN/Inf particle stops here, before it is located or enters the drag
    // (the start-up exchange comes before the first DEM interval)
    guard_.checkParticles(dem_->step(), P_, [this](bool finite){ return writeLastState(finite, started_); });
    auto t1 = steadyClock::now();
    time_.exchange += seconds(t0, t1);

    // locate
    if (manyToMany) locateReceived(); else locateParticles();
    auto t2 = steadyClock::now();
    time_.locate += seconds(t1, t2);

    // gas velocity seen by the particles: the cell-centre U, or the interstitial
    // velocity of the gas volume flux, reconstruct(phi)/eps (continuity-consistent)
    tmp<volVectorField> tUgas;
    if (fluxVelocity_ && mesh_.foundObject<surfaceScalarField>("phi"))
    {
        tUgas = fvc::reconstruct(mesh_.lookupObject<surfaceScalarField>("phi"))/voidfraction;
    }
    else
    {
        tUgas = tmp<volVectorField>(U);
    }
    const volVectorField& Ugas = tUgas();

    // voidage, eqs. (7)-(8)
    const scalarField& V = mesh_.V();
    const label weighed = voidage_->solidVolume(P_, locate_, Vs_, [this](scalarField& f){ sumFound(f); });
    // the time averages take the voidage model's solid volume, before any smoothing
    if (started_ && averages_.valid()) averages_->add(Vs_, P_, mesh_.time().deltaTValue());
    if (smoothing_->active())
    {
        scalarField alphaS(Vs_/V);                 // the solid fraction, spread over smoothingLength
        smoothing_->smooth(alphaS);
        Vs_ = alphaS*V;
    }
    const scalarField eps(max(1 - Vs_/V, alphaMin_));
    // eps at the particles: the cell value, or interpolated to the particle's position
    autoPtr<volScalarField> epsField;
    tmp<pointScalarField> epsPoints;
    if (epsAtParticle_)
    {
        epsField.reset(new volScalarField
        (
            IOobject("epsParticles", mesh_.time().timeName(), mesh_, IOobject::NO_READ, IOobject::NO_WRITE, false),
            mesh_, dimensionedScalar("one", dimless, 1.0), "zeroGradient"
        ));
        epsField->primitiveFieldRef() = eps;
        epsField->correctBoundaryConditions();
        epsPoints = volPointInterpolation::New(mesh_).interpolate(epsField());
    }
    auto t3 = steadyClock::now();
    time_.voidage += seconds(t2, t3);

    // gas velocity at the particles and the Di Felice force, eqs. (9)-(13)
    // (interpolationCellPoint: the cell value and the point values of its tetrahedron)
    tmp<pointVectorField> UPoints;
    if (interpolation_ == interpolationType::cellPoint)
    {
        UPoints = volPointInterpolation::New(mesh_).interpolate(Ugas);
    }
    if ((UPoints.valid() || epsPoints.valid()) && !tets_.valid())
    {
        tets_.reset(new tetWeights(mesh_));
    }
    // model A: grad p at the particles from the face pressures of the gas's
    // half-cell balance (Ksl and eps as the solver used them for p)
    tmp<volVectorField> tgradp;
    if (modelType_ == form::A)
    {
        // the solver's g (constant/g): OpenFOAM v1912 registers it on the Time, not the mesh
        const objectRegistry& db = mesh_.time();
        if (!db.foundObject<uniformDimensionedVectorField>("g"))
        {
            FatalErrorInFunction
                << "modelType A needs gravity g (constant/g) registered by the solver; not found"
                << exit(FatalError);
        }
        const vector g = db.lookupObject<uniformDimensionedVectorField>("g").value();
        tgradp = particlePressureGradient(p, Ksl, voidfraction, g);
    }

    beta_.assign(n, 0.0);
    uf_.assign(3*std::size_t(n), 0.0);
    fExpl_.assign(3*std::size_t(n), 0.0);
    scalarField sumBeta(mesh_.nCells(), 0.0);
    vectorField sumBetaSlip(mesh_.nCells(), Zero);   // sum beta_i (u_i - v_i)
    vector fSum(Zero);
    scalar fMag = 0;
    const vectorField& Uc = U.primitiveField();

    for (label i = 0; i < n; ++i)
    {
        const label c = P_.cell[i];
        if (c < 0) continue;
        // gas velocity and eps at the particle: the cell values, or interpolated with the
        // particle's tet and weights found once for both
        vector ui = Ugas[c];
        scalar epsi = eps[c];
        if (UPoints.valid() || epsPoints.valid())
        {
            const tetWeights::weights w = tets_->find(P_.position(i), c);
            if (UPoints.valid()) ui = tetWeights::interpolate(Ugas.primitiveField(), UPoints().primitiveField(), w);
            if (epsPoints.valid())
            {
                epsi = max(tetWeights::interpolate(epsField().primitiveField(), epsPoints().primitiveField(), w), alphaMin_);
            }
        }
        const vector Ur = ui - P_.velocity(i);
        scalar b = drag_->beta(epsi, mag(Ur), P_.radius(i));        // model B, eq. (9)
        if (modelType_ == form::A) b *= epsi;                        // drag alone: f0 eps^-chi
        if (!std::isfinite(b) || !std::isfinite(ui.x() + ui.y() + ui.z()))
        {
            FatalErrorInFunction
                << "non-finite drag for particle " << i + 1 << " at " << P_.position(i)
                << " in cell " << c << ": eps " << epsi << " gas velocity " << ui
                << " particle velocity " << P_.velocity(i) << exit(FatalError);
        }
        beta_[i] = b;
        for (direction d = 0; d < 3; ++d) uf_[3*i + d] = ui[d];
        if (modelType_ == form::A)
        {
            // pressure-gradient force -V_p grad(P), P = rho p
            const vector fp = -P_.volume(i)*rhoF_*tgradp()[c];
            for (direction d = 0; d < 3; ++d) fExpl_[3*i + d] = fp[d];
        }
        sumBeta[c] += b;
        sumBetaSlip[c] += b*Ur;
        fSum += b*Ur;
        fMag += b*mag(Ur);
    }

    // the momentum exchange spread like the solid volume: per volume, conservatively, so
    // that sum_c Ksl (U - Us) V stays sum_i beta_i (u_i - v_i)
    if (smoothing_->active())
    {
        scalarField b(sumBeta/V);
        vectorField bs(sumBetaSlip/V);
        smoothing_->smooth(b);
        smoothing_->smooth(bs);
        sumBeta = b*V;
        sumBetaSlip = bs*V;
    }

    // gas side: Ksl [kg/m3/s], Us with Ksl (U - Us) V = sum beta_i (u_i - v_i) per cell
    scalarField& K = Ksl.primitiveFieldRef();
    vectorField& Usc = Us.primitiveFieldRef();
    forAll(K, c)
    {
        if (gasFeedback_ && sumBeta[c] > 0)
        {
            K[c] = sumBeta[c]/V[c];
            Usc[c] = Uc[c] - sumBetaSlip[c]/sumBeta[c];  // = sum beta v / sum beta when u_i = U
        }
        else
        {
            K[c] = 0;
            Usc[c] = Zero;
        }
    }
    voidfraction.primitiveFieldRef() = gasFeedback_ ? eps : scalarField(eps.size(), 1.0);
    voidfraction.correctBoundaryConditions();
    Ksl.correctBoundaryConditions();
    Us.correctBoundaryConditions();

    // Newton's third law, every interval
    particleForce_ = returnReduce(fSum, sumOp<vector>());
    gasSource_ = gSum(K*(Uc - Usc)*V);
    const scalar scale = returnReduce(fMag, sumOp<scalar>());
    thirdLawError_ = gasFeedback_ && scale > 0 ? mag(particleForce_ - gasSource_)/scale : 0;
    auto t4 = steadyClock::now();
    time_.force += seconds(t3, t4);

    if (restarted_ && !started_)
    {
        // first exchange after a restart: keep the checkpoint's forces
    }
    else if (manyToMany)
    {
        returnForces();
    }
    else
    {
        dem_->setForces(beta_, uf_, fExpl_);
    }
    time_.exchange += seconds(t4, steadyClock::now());
    record(weighed);
}

// * * * * * * * * * * * * * * * * * Step  * * * * * * * * * * * * * * * * //

void Foam::cfdDem::liggghtsCoupling::evolve
(
    const volVectorField& U,
    const volScalarField& p,
    volScalarField& voidfraction,
    volScalarField& Ksl,
    volVectorField& Us
)
{
    auto now = steadyClock::now();
    const scalar dtCfd = mesh_.time().deltaTValue();
    // a corrupt gas state stops here, before it enters the particle forces
    guard_.checkGas(dem_->step(), U, [this](bool finite){ return writeLastState(finite, false); });
    time_.guard += seconds(now, steadyClock::now());
    if (!started_)
    {
        wallStart_ = now;
        startTime_ = mesh_.time().value() - dtCfd;
        exchange(U, p, voidfraction, Ksl, Us);     // forces for the first interval
        started_ = true;
        particleChecks(U);
        guardCheck(U, voidfraction, Ksl, Us, false);
    }
    else
    {
        time_.cfd += seconds(lastExit_, now);
    }
    if (mag(dem_->timeStep()*couplingInterval_ - dtCfd) > 1e-9*dtCfd)
    {
        FatalErrorInFunction
            << "CFD deltaT changed to " << dtCfd << " s; it must stay DEM dt x couplingInterval = "
            << dem_->timeStep()*couplingInterval_ << " s" << exit(FatalError);
    }

    auto t0 = steadyClock::now();
    dem_->run(couplingInterval_);
    time_.dem += seconds(t0, steadyClock::now());

    exchange(U, p, voidfraction, Ksl, Us);
    // particles inserted after the start: their checks now
    if (!particleChecksDone_ && nParticles() > 0) particleChecks(U);
    auto t1 = steadyClock::now();
    guardCheck(U, voidfraction, Ksl, Us, true);
    time_.guard += seconds(t1, steadyClock::now());
    ++nCouplings_;
    if (nParticles() == 0 && hadParticles_)
    {
        // nothing left to couple: the solver writes this time (gas fields and cfdDemState)
        // and ends, exit 0
        ended_ = true;
        if (averages_.valid()) averages_->update();
        emptiedAt_ = mesh_.time().value();
        Info<< "cfdDem: all particles left the domain at t = " << mesh_.time().timeName()
            << " s (DEM step " << dem_->step() << "); stopping: the gas of this time is the last"
            << " checkpoint" << nl;
    }
    lastExit_ = steadyClock::now();
}

void Foam::cfdDem::liggghtsCoupling::guardCheck
(
    const volVectorField& U,
    const volScalarField& voidfraction,
    const volScalarField& Ksl,
    const volVectorField& Us,
    bool demAtTime
)
{
    guard_.check(dem_->step(), P_, beta_, rhoParticle_, voidfraction, Ksl, Us, U,
                 [this, demAtTime](bool finite){ return writeLastState(finite, demAtTime); });
}

std::string Foam::cfdDem::liggghtsCoupling::writeLastState(bool finite, bool demAtTime)
{
    // the particles' time: the DEM has run this step's interval (demAtTime), or is still at
    // the last gas time; the guard's message and the last state carry that time.  The gas
    // fields are those of the last gas solution (the ones the particles saw), eps, Ksl, Us
    // those exchanged with the particles
    Time& time = const_cast<Time&>(mesh_.time());
    if (!demAtTime) time.setTime(time.value() - time.deltaTValue(), time.timeIndex() - 1);
    const std::string step = std::to_string(dem_->step());
    const std::string dump = "guard-" + step + ".dump";
    if (!finite || dem_->step() == demStep0_)
    {
        dem_->command("write_dump all custom " + dump + " id type x y z vx vy vz radius");
        if (!finite) return dump + " (particles; not restartable: non-finite values)";
        return "none new: nothing has run, the start state (time " + std::string(startTimeName_)
             + ") is the last one; particles in " + dump;
    }
    if (mesh_.foundObject<volScalarField>("pPa") && mesh_.foundObject<volScalarField>("p"))
    {
        // the kinematic pressure in Pa, as the solver writes it at its write times
        volScalarField& pPa = const_cast<volScalarField&>(mesh_.lookupObject<volScalarField>("pPa"));
        pPa == dimensionedScalar("rho", dimDensity, rhoF_)*mesh_.lookupObject<volScalarField>("p");
    }
    if (averages_.valid()) averages_->update();
    // no older particle state beside the new gas fields until the new restart is complete
    if (Pstream::master()) rm(restartFile(time.timeName()));
    time.writeNow();
    writeCheckpoint(time.timeName());
    return "checkpoint " + std::string(time.timeName()) + "/ (gas fields and liggghts.restart:"
         " inspect it, or continue from it with startFrom latestTime)";
}


// * * * * * * * * * * * * * * * * Reports * * * * * * * * * * * * * * * * //

Foam::scalar Foam::cfdDem::liggghtsCoupling::solidVolumeOnMesh() const
{
    return gSum(Vs_);
}

Foam::scalar Foam::cfdDem::liggghtsCoupling::particleVolume() const
{
    scalar v = 0;
    for (label i = 0; i < P_.n; ++i)
    {
        if (P_.cell[i] >= 0) v += P_.volume(i);
    }
    return returnReduce(v, sumOp<scalar>());
}

Foam::scalar Foam::cfdDem::liggghtsCoupling::pressureDrop(const volScalarField& p) const
{
    const label in = mesh_.boundaryMesh().findPatchID("inlet");
    const label out = mesh_.boundaryMesh().findPatchID("outlet");
    if (in < 0 || out < 0) return 0;
    auto mean = [&](label patchi)
    {
        const scalarField& A = mesh_.magSf().boundaryField()[patchi];
        return gSum(A*p.boundaryField()[patchi])/max(gSum(A), VSMALL);
    };
    return rhoF_*(mean(in) - mean(out));
}

Foam::fileName Foam::cfdDem::liggghtsCoupling::restartFile(const word& timeName) const
{
    return mesh_.time().globalPath()/timeName/"liggghts.restart";
}

void Foam::cfdDem::liggghtsCoupling::writeCheckpoint(const word& timeName) const
{
    // the gas fields are written; then cfdDemState (the DEM step and particle count the
    // checkpoint holds, checked when a run continues from it); the LIGGGHTS restart
    // (particles, contact and liquid-bridge history, per-atom coupling forces, total forces
    // and torques) goes last, under a temporary name renamed when complete, so a killed run
    // leaves no half checkpoint.  With no particle left LIGGGHTS cannot write a restart:
    // the checkpoint is the gas and cfdDemState (particles 0), and a run started from it ends
    const fileName file(restartFile(timeName));
    const label n = nParticles();
    if (Pstream::master()) mkDir(file.path());
    if (n > 0) dem_->writeCheckpoint(file + ".tmp");
    if (Pstream::master())
    {
        OFstream os(stateFile(timeName));
        IOobject::writeBanner(os);
        // a FoamFile header: OpenFOAM's utilities (postProcess, foamToVTK) read the time folder
        os  << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n"
            << "    location    \"" << timeName << "\";\n    object      cfdDemState;\n}\n"
            << "// written by cfdDemFoam (couplingModel liggghts) with each checkpoint" << nl
            << "demStep     " << label(dem_->step()) << ";" << nl
            << "particles   " << n << ";" << nl;
        if (averages_.valid())
        {
            os.precision(15);
            os << "averagingTime " << averages_->averagingTime() << ";" << nl;
        }
        if (emptiedAt_ >= 0) os << "bedEmptiedAt " << Time::timeName(emptiedAt_) << ";" << nl;
        os.flush();
        if (!os.good())
        {
            FatalErrorInFunction << "cannot write " << os.name() << exit(FatalError);
        }
        if (n > 0 && !Foam::mv(file + ".tmp", file))
        {
            FatalErrorInFunction << "cannot rename " << file << ".tmp to " << file << exit(FatalError);
        }
    }
}

void Foam::cfdDem::liggghtsCoupling::write() const
{
    if (!started_) return;
    if (mesh_.time().writeTime()) writeCheckpoint(mesh_.time().timeName());
    const Time& t = mesh_.time();
    const scalar wall = seconds(wallStart_, steadyClock::now());
    const scalar done = t.value() - startTime_;
    // 0 at the end (not -5e-15 from the time sum's round-off)
    const scalar left = t.endTime().value() - t.value();
    const scalar eta = done > 0 && left > 0.5*t.deltaTValue() ? wall*left/done : 0;
    Info<< "cfdDem: t = " << t.timeName() << " s, wall " << wall << " s, ETA " << eta
        << " s, DEM step " << dem_->step() << ", particles "
        << nParticles() - nLost_
        << " (" << nLost_ << " outside the mesh)";
    if (mesh_.foundObject<volScalarField>("p"))
    {
        Info<< ", dP(inlet-outlet) " << pressureDrop(mesh_.lookupObject<volScalarField>("p")) << " Pa";
    }
    Info<< ", third-law error " << thirdLawError_ << nl;
}
