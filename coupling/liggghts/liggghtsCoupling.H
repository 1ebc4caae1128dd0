/*---------------------------------------------------------------------------*\
    cfdDem: liggghtsCoupling  (couplingModel liggghts;)

    LIGGGHTS inside the solver's MPI job.  Each CFD step (= couplingInterval
    DEM steps) evolve() does, data flowing one way:

        DEM run -> gather particles -> locate -> voidage eps -> gas velocity at
        the particles -> Di Felice force (eqs. 9-13, model A or B) -> forces to
        LIGGGHTS' couple/cfd/force(/implicit) -> Ksl, Us for the gas

    Ksl and Us are built from the per-particle coefficients beta_i = |f_i|/|u_i - v_i|:
        Ksl = sum beta_i / V_cell,  Us = U - sum beta_i (u_i - v_i) / sum beta_i
    (= sum beta_i v_i / sum beta_i when u_i is the cell's U),
    so the source Ksl (U - Us) V_cell over the mesh is minus the drag summed
    over the particles (Newton's third law) to round-off.
\*---------------------------------------------------------------------------*/
#ifndef cfdDem_liggghtsCoupling_H
#define cfdDem_liggghtsCoupling_H

#include "couplingModel.H"
#include "particleCloud.H"
#include "particleLocator.H"
#include "voidageModel.H"
#include "dragModel.H"
#include "couplingGuard.H"
#include "diffusionSmoothing.H"
#include "tetWeights.H"
#include "particleAverages.H"
#include <memory>
#include <chrono>

namespace cfdDemLiggghts { class demEngine; }
namespace cfdDemExchange { class particleExchange; }

namespace Foam
{
namespace cfdDem
{

class liggghtsCoupling : public couplingModel
{
public:
    enum class form { A, B };
    enum class interpolationType { cell, cellPoint };
    //- allreduce: every particle to every rank; manyToMany: each particle to the ranks
    //  whose sub-mesh it reaches (coupling/exchange/particleExchange.h)
    enum class exchangeType { allreduce, manyToMany };

    //- Accumulated wall time per phase [s]
    struct timing
    {
        scalar dem = 0, exchange = 0, locate = 0, voidage = 0, force = 0, cfd = 0, guard = 0;
    };

    //- Per rank, summed over the couplings: what the exchange cost this rank
    struct exchangeStats
    {
        scalar received = 0;        // particles this rank's CFD side received
        scalar located = 0;         // of them, owned here (centre in one of its cells)
        scalar weighed = 0;         // of them, placing volume in its cells
        scalar demLocal = 0;        // particles LIGGGHTS holds on this rank
        scalar demOwnedHere = 0;    // of them, owned by this rank's cells (manyToMany):
                                    // their forces need not travel
        scalar bytesSent = 0, bytesReceived = 0;
        scalar memory = 0;          // the largest, over the couplings [bytes]
        timing time;                // exchange, locate, voidage, force of the couplings
        timing last;                // time_ at the last record()
        label couplings = 0;        // the start-up exchange not counted (first touch of
                                    // every buffer: several times a coupling's cost)
    };

private:
    // settings from couplingProperties
    fileName demScript_;
    label couplingInterval_;
    form modelType_;
    scalar alphaMin_;
    interpolationType interpolation_;
    bool fluxVelocity_;                    // gas velocity from reconstruct(phi)/eps
    bool gasFeedback_;
    bool epsAtParticle_ = false;           // particleVoidage cellPoint: eps interpolated to the particle
    scalar smoothingLength_ = 0;           // [m], the diffusion filter's length; 0 = off
    scalar averageFrom_ = 0;               // [s] the time averages (particleAverages) start here
    exchangeType exchangeType_ = exchangeType::manyToMany;
    scalar rhoF_, nuF_;

    std::unique_ptr<::cfdDemLiggghts::demEngine> dem_;
    std::unique_ptr<::cfdDemExchange::particleExchange> router_;   // manyToMany
    // manyToMany, DEM side: this rank's atoms and the ranks' answers per sent entry
    std::vector<int> localTag_;
    std::vector<double> localX_, localV_, localR_, localHalo_, sendBuf_, recvBuf_;
    std::vector<int> ownerEntry_;          // per local atom: the entry of its owner, -1: lost
    // scratch of the exchange rounds, kept between couplings (a fresh allocation of
    // these MB-sized buffers costs page faults every coupling); the rounds after the
    // first reuse sendBuf_ (per sent entry) and recvBuf_ (per received particle)
    std::vector<double> perLocal_, fLocal_;
    std::vector<std::pair<label, label>> seeds_;   // (id, cell) of the last exchange, by id
    exchangeStats stats_;
    particleLocator locate_;
    autoPtr<voidageModel> voidage_;
    autoPtr<dragModel> drag_;
    couplingGuard guard_;                  // blow-up precursors, every interval
    autoPtr<tetWeights> tets_;             // each cell's tetrahedra, for the interpolation at the particle
    autoPtr<diffusionSmoothing> smoothing_;// solid fraction and momentum exchange over smoothingLength
    scalar rhoParticle_ = 0;               // smallest particle density [kg/m3]
    autoPtr<particleAverages> averages_;   // solidFractionMean, particleVelocityMean

    particleCloud P_;
    labelList seed_;                       // last cell of each particle
    std::vector<double> beta_, uf_, fExpl_;
    scalarField Vs_;                       // solid volume per cell [m3]

    bool started_ = false;
    bool particleChecksDone_ = false;
    bool restarted_ = false;               // from a checkpoint with its coupling forces
    label nCouplings_ = 0;
    label nLost_ = 0;
    bool allowDemOutsideMesh_ = false;     // particles outside the mesh at their first coupling: a warning, not a stop
    bool fromCheckpoint_ = false;          // continued from a coupled checkpoint
    scalar thirdLawError_ = 0;             // |sum f_i + int F dV| / sum|f_i|
    vector particleForce_ = Zero;          // sum of drag over the particles [N]
    vector gasSource_ = Zero;              // int Ksl (U - Us) dV [N]
    timing time_;
    std::chrono::steady_clock::time_point wallStart_, lastExit_;
    scalar startTime_ = 0;

    void readSettings();
    // the pressure solver's GAMG settings against the ranks' cells (parallel)
    void pressureSolverCheck() const;
    // the start-up checks of particles and cells; false when there are no particles yet
    // (they run again at the first coupling with particles)
    bool startupChecks(const volVectorField& U) const;
    // particles outside the mesh at their first coupling: a stop unless allowDemOutsideMesh
    void checkParticlesInMesh() const;
    // both, and the guard's particle density: at the start, or at the first coupling with
    // particles when a run starts with none (particleChecksDone_)
    void particleChecks(const volVectorField& U);
    //- start-up: each rank's particle and cell counts (min / mean / max), to see the balance
    void balanceReport() const;
    //- manyToMany: of this rank's DEM particles, those whose centre is in its own cells
    //  (the rest go to another rank and back every coupling); -1 for allreduce
    label demOwnedHere() const;
    void exchange
    (
        const volVectorField& U,
        const volScalarField& p,
        volScalarField& voidfraction,
        volScalarField& Ksl,
        volVectorField& Us
    );
    void locateParticles();
    //- manyToMany: this rank's atoms to the ranks that need them (P_ = what it received)
    void receiveParticles();
    //- manyToMany: locate what was received, one owner per particle (decided by the DEM
    //  rank holding it: the lowest rank that found its centre), lost ones counted once
    void locateReceived();
    //- manyToMany: the fractions of each particle's volume found, summed over its ranks
    void sumFound(scalarField& found);
    //- manyToMany: the owners' beta, uf, explicit force back to the DEM ranks
    void returnForces();
    //- exchange figures of this coupling (bytes since the last call)
    void record(label weighed);
    //- the per-rank summary: printed, and written to postProcessing/exchange.json
    void reportExchange() const;
    //- bytes the exchange holds on this rank
    scalar exchangeMemory() const;
    //- the lost particles' report (count, ascending ids, the first ten shown; a
    //  warning when the count changes)
    void reportLost(label nLost, const labelList& ids);
    //- the guard's checks after an exchange (demAtTime: after this step's DEM interval)
    void guardCheck(const volVectorField& U, const volScalarField& voidfraction,
                    const volScalarField& Ksl, const volVectorField& Us, bool demAtTime);
    long demStep0_ = 0;                    // DEM step at the start of this run
    word startTimeName_;                   // time folder the run started from
    bool ended_ = false;                   // every particle has left the domain
    bool hadParticles_ = false;            // this run has had particles (a gas-only start
                                           // may insert them later)
    scalar emptiedAt_ = -1;                // gas time at which the last one left [s]

    label nLive_ = 0;                      // particles in the DEM at the last exchange
    //- Number of particles in the DEM (the last gathered state, counted once per exchange)
    label nParticles() const;
    //- The coupling's record of a checkpoint, <case>/<time>/cfdDemState (an OpenFOAM
    //  dictionary: demStep, particles, bedEmptiedAt), written before liggghts.restart
    //  is renamed into place
    fileName stateFile(const word& timeName) const;
    //- Start-up: refuse a start time that the particles cannot continue from (false:
    //  the start checkpoint has no particles left, nothing to run)
    bool checkStartTime(const dictionary& dict, const fileName& script, dictionary& state) const;
    //- Start-up from a checkpoint: the DEM script must have read its restart
    void checkRestartStep(const dictionary& dict, const fileName& script, const dictionary& state) const;

    //- A checkpoint: the gas fields are written; <time>/liggghts.restart goes last,
    //  under a temporary name renamed when complete
    void writeCheckpoint(const word& timeName) const;
    //- The guard's last state.  Finite: a checkpoint at the particles' time (demAtTime:
    //  the DEM has run this step's interval, else it is still at the last gas time), which
    //  a run continues from as from any checkpoint; nothing if nothing ran.  Non-finite:
    //  a particle dump only
    std::string writeLastState(bool finite, bool demAtTime);
    scalar pressureDrop(const volScalarField& p) const;

public:
    TypeName("liggghts");

    liggghtsCoupling(const dictionary& dict, const fvMesh& mesh);
    ~liggghtsCoupling();

    void evolve
    (
        const volVectorField& U,
        const volScalarField& p,
        volScalarField& voidfraction,
        volScalarField& Ksl,
        volVectorField& Us
    ) override;

    void write() const override;

    bool ended() const override { return ended_; }

    //- The LIGGGHTS restart of a checkpoint: <case>/<time>/liggghts.restart
    fileName restartFile(const word& timeName) const;
    bool moving() const override { return true; }

    // read-outs for tests and reports
    label nParticlesLost() const { return nLost_; }
    scalar thirdLawError() const { return thirdLawError_; }
    const vector& particleForce() const { return particleForce_; }
    const vector& gasSource() const { return gasSource_; }
    scalar solidVolumeOnMesh() const;       // sum of Vs over the mesh [m3]
    scalar particleVolume() const;          // of the particles inside [m3]
    const timing& times() const { return time_; }
    exchangeType exchangeMode() const { return exchangeType_; }
};

} // namespace cfdDem
} // namespace Foam

#endif
