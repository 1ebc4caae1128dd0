/*---------------------------------------------------------------------------*\
    cfdDem: demEngine

    LIGGGHTS running in-process on a duplicate of MPI_COMM_WORLD.  This is the
    only place that sees LIGGGHTS: the OpenFOAM side talks to it through plain
    arrays indexed by particle id - 1 (LIGGGHTS' "tag"), the same on every rank.

    The DEM script carries LIGGGHTS' own coupling fixes, as CFDEMcoupling's do:
        fix cfd  all couple/cfd couple_every N mpi
        fix cfd2 all couple/cfd/force             (force held between couplings)
     or fix cfd2 all couple/cfd/force/implicit    (Ksl (uf - v) every DEM step)
    Their per-atom properties (dragforce; Ksl, uf) are written here for the
    local atoms after each coupling.
\*---------------------------------------------------------------------------*/
#ifndef cfdDem_demEngine_h
#define cfdDem_demEngine_h

#include <mpi.h>
#include <stdexcept>
#include <string>
#include <vector>

namespace LAMMPS_NS { class LAMMPS; class Fix; }

namespace cfdDemLiggghts
{

// the job was started wrongly (not a fault of the DEM script)
struct launchError : std::runtime_error
{
    using std::runtime_error::runtime_error;
};

// the refusal of a serial solver started by mpirun on `ranks` ranks (-parallel forgotten);
// the solver says it from the launcher's rank count, demEngine from MPI's
inline std::string serialUnderMpirun(int ranks)
{
    const std::string n = std::to_string(ranks);
    return "the solver runs serially on each of " + n + " MPI ranks (mpirun without -parallel):"
        " each would solve the whole gas in the same case folder and write over the others'"
        " time folders. Run in parallel with `mpirun -np " + n + " cfdDemFoam -parallel`"
        " (after decomposePar), or serially without mpirun";
}

class demEngine
{
    LAMMPS_NS::LAMMPS* lmp_ = nullptr;
    MPI_Comm comm_;
    bool ownsMpi_ = false;
    bool firstRun_ = true;

    LAMMPS_NS::Fix* dragforce_ = nullptr;   // vector per atom [N]
    LAMMPS_NS::Fix* Ksl_ = nullptr;         // scalar per atom [kg/s], implicit only
    LAMMPS_NS::Fix* uf_ = nullptr;          // vector per atom [m/s], implicit only
    LAMMPS_NS::Fix* fStore_ = nullptr;      // total force per atom, kept in checkpoints
    LAMMPS_NS::Fix* tStore_ = nullptr;      // total torque per atom, kept in checkpoints
    bool restore_ = false;                  // next run: setup, then the stored f, torque

    int nMax_ = 0;                          // largest particle id
    std::vector<double> buf_;               // reduction buffer

public:

    //- Start LIGGGHTS and run the script (up to its first coupled run)
    //  (preamble: LIGGGHTS commands run before the script, e.g. variables)
    demEngine(const std::string& script, const std::string& logFile, bool screen,
              const std::vector<std::string>& preamble = {});
    ~demEngine();
    demEngine(const demEngine&) = delete;
    demEngine& operator=(const demEngine&) = delete;

    //- Mikami plugin version linked in (0 when built without it)
    static int mikamiPluginVersion();

    double timeStep() const;
    long step() const;
    //- Whether the script reads the checkpoint the coupling gives it (it names
    //  cfdDemRestartFile, e.g. if "${cfdDemRestart} == 1" then "read_restart ${cfdDemRestartFile}")
    static bool readsCheckpoint(const std::string& script);
    //- "script:line: log ..." of the script's first `log` command, else empty
    static std::string logCommand(const std::string& script);
    bool implicitForce() const { return Ksl_ != nullptr; }
    //- The `couple_every` of the script's fix couple/cfd (-1 when absent)
    int coupleEvery() const { return coupleEvery_; }

    //- Any non-zero per-atom coupling force/coefficient (as restored by read_restart)
    bool couplingForcesSet() const;

    //- Global DEM box [m] (LIGGGHTS' domain boxlo, boxhi)
    void box(double lo[3], double hi[3]) const;

    //- One LIGGGHTS command (e.g. write_restart), on every rank
    void command(const std::string& line);

    //- Smallest and largest particle density [kg/m3] over all particles
    void densityRange(double& lo, double& hi) const;

    //- Advance nSteps DEM steps
    void run(int nSteps);

    //- Checkpoint: the LIGGGHTS restart, with every atom's total force and torque of the step
    //  (the first half-kick of the next interval uses them); the next run() sets up afresh
    //  and restores them, as a run continued from the checkpoint does
    void writeCheckpoint(const std::string& file);

    //- Continue from a checkpoint read by the script: the first run starts with the
    //  stored total forces and torques instead of LIGGGHTS' setup ones (which re-evaluate
    //  damping, the implicit drag and tangential damping with full-step velocities)
    void resumeFromCheckpoint() { restore_ = true; }

    //- Every particle to every rank (as CFDEMcoupling's twoWayMPI):
    //  x, v [3 n], r [n], n = largest id; r = 0 marks an unused id.
    int gather(std::vector<double>& x, std::vector<double>& v, std::vector<double>& r);

    //- Per-particle coupling data, arrays [n] / [3 n] as from gather(), the
    //  rank holding a particle's cell sets its entries, the others leave 0:
    //  beta [kg/s] with drag beta (uf - v), and an explicit extra force [N]
    void setForces
    (
        const std::vector<double>& beta,
        const std::vector<double>& uf,
        const std::vector<double>& fExplicit
    );

    //- Sum over ranks in place
    void sumAll(double* a, int n) const;

    // exchange manyToMany: each rank's own atoms only

    //- This rank's atoms in ascending id: tag [n], x, v [3 n], r [n] (x mapped into a
    //  periodic box);
    //  also finds the atoms LIGGGHTS removed since the last call (departed())
    int localParticles(std::vector<int>& tag, std::vector<double>& x,
                       std::vector<double>& v, std::vector<double>& r);

    //- Ids of the atoms removed since the previous localParticles(), ascending, the
    //  same on every rank (found from the atoms that left or entered each rank, not
    //  from a list of all atoms)
    const std::vector<int>& departed() const { return departed_; }

    //- Coupling data of this rank's atoms, as ordered by the last localParticles()
    //  (nothing has run since): beta [n], uf [3 n], explicit force [3 n]
    void setLocalForces(const double* beta, const double* uf, const double* fExplicit);

    MPI_Comm comm() const { return comm_; }

    //- Bytes held by the exchange's buffers here (allreduce: the 7 N reduction buffer)
    double bufferBytes() const
    {
        return double(buf_.capacity()*sizeof(double) + (localTags_.capacity() + order_.capacity())*sizeof(int));
    }
    //- Number of this rank's atoms
    int nLocal() const;

private:
    int coupleEvery_ = -1;
    std::vector<int> localTags_;            // sorted tags of the last localParticles()
    int localMaxTag_ = 0;                   // largest tag then, over all ranks
    std::vector<int> departed_;
    std::vector<int> order_;                // atom index of each localParticles() entry
    std::vector<int> left_, entered_;       // scratch
    //- the coupling data of local atom i (tag k's entries of the arrays)
    void applyForce(int i, double beta, const double* uf, const double* fExplicit);
    //- the couple_every argument of 'fix ... couple/cfd' as written in the script
    static std::string coupleEveryToken(const std::string& script);
    //- its value (a literal or a LIGGGHTS variable), once the script has run
    int resolveCoupleEvery(const std::string& token) const;
};

} // namespace cfdDemLiggghts

#endif
