// LIGGGHTS side of the coupling: only LIGGGHTS, MPI and std headers here.
#include "demEngine.h"

#include "lammps.h"
#include "input.h"
#include "variable.h"
#include "atom.h"
#include "modify.h"
#include "fix.h"
#include "update.h"
#include "error.h"
#include "domain.h"
#include "universe.h"

#include <algorithm>
#include <set>
#include <utility>
#include <iterator>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <cstring>
#include <cstdio>
#include <iostream>
#include <cstdlib>

#ifdef CFDDEM_HAVE_MIKAMI
extern "C" int cfddem_mikami_plugin_version();
#endif

namespace cfdDemLiggghts
{

namespace
{
    // LIGGGHTS' error->all() ends the process with exit(1) after writing its message to
    // the screen (here /dev/null) and the log: repeat the log's last ERROR line on stderr,
    // so the user sees why the run stopped and which file to read.
    std::string exitLog, exitScript;
    bool exitReport = false;
    bool errorShown = false;        // the screen stream below has passed an ERROR on
    int exitRank = 0;               // this rank in the DEM's communicator: rank 0 reports
    FILE* exitLogFile = nullptr;    // LIGGGHTS' log, flushed before it is read for error->one

    std::string firstWord(const std::string& line)
    {
        std::istringstream words(line);
        std::string w;
        words >> w;
        return w;
    }

    std::string trimmed(std::string line)
    {
        line.erase(line.find_last_not_of(" \t\r") + 1);
        return line;
    }

    // a '$' that LIGGGHTS substitutes: outside quotes, before a comment
    bool substitutes(const std::string& line)
    {
        char quote = 0;
        for (const char c : line)
        {
            if (quote) { if (c == quote) quote = 0; continue; }
            if (c == '"' || c == '\'') quote = c;
            else if (c == '#') return false;
            else if (c == '$') return true;
        }
        return false;
    }

    // The script line of the command that failed, as "file:line: text", or "" when the
    // error did not come from a command of the scripts (a run's set-up, the coupling).
    // The log echoes each command as read (-echo log) and again after each variable
    // substitution: the echoes just above the error that still hold a '$' belong to it,
    // and the first of them is the line as written.  It is looked for in the files the
    // log shows included (the latest first) and then in the script: the k-th time the
    // same line was read since that file was included is its k-th line of that text.
    std::string failedCommand(const std::vector<std::string>& log, std::size_t error)
    {
        if (error == 0) return "";
        const std::string command = firstWord(log[error - 1]);
        if (command.empty() || command == "run") return "";
        std::size_t first = error - 1;
        while (first > 0 && firstWord(log[first - 1]) == command && substitutes(log[first - 1])) --first;
        const std::string wanted = trimmed(log[first]);

        std::vector<std::pair<std::string, std::size_t>> files;      // (file, log line it was included at)
        for (std::size_t i = first; i-- > 0;)
        {
            if (firstWord(log[i]) != "include" || substitutes(log[i])) continue;
            std::istringstream words(log[i]);
            std::string word, path;
            words >> word >> path;
            if (path.size() > 1 && (path.front() == '"' || path.front() == '\'')) path = path.substr(1, path.size() - 2);
            bool seen = false;
            for (const auto& f : files) seen = seen || f.first == path;
            if (!seen) files.emplace_back(path, i);
        }
        files.emplace_back(exitScript, 0);
        for (const auto& f : files)
        {
            std::size_t before = 0;
            for (std::size_t j = f.second; j < first; ++j) before += trimmed(log[j]) == wanted;
            std::ifstream in(f.first);
            std::string line;
            for (int n = 1; std::getline(in, line); ++n)
            {
                if (trimmed(line) != wanted) continue;
                if (before-- > 0) continue;
                char* full = realpath(f.first.c_str(), nullptr);
                const std::string where = full ? std::string(full) : f.first;
                std::free(full);
                return where + ":" + std::to_string(n) + ": " + wanted;
            }
        }
        return "";
    }

    // the log's lines, and in error the index of its last ERROR line (none: its end)
    std::vector<std::string> readLog(std::size_t& error)
    {
        std::ifstream in(exitLog);
        std::vector<std::string> log;
        for (std::string line; std::getline(in, line);) log.push_back(line);
        error = log.size();
        for (std::size_t i = log.size(); i-- > 0;)
            if (log[i].compare(0, 5, "ERROR") == 0) { error = i; break; }
        return log;
    }

    // "    the command: file:line: text" on stderr when the error came from a script line
    void reportFailedCommand(const std::vector<std::string>& log, std::size_t error)
    {
        const std::string where = failedCommand(log, error);
        if (!where.empty()) std::fprintf(stderr, "    the command: %s\n", where.c_str());
    }

    // at exit after LIGGGHTS' error->all (which closed the log): the log's last ERROR
    // line on stderr, unless the screen stream has shown it, and the script line of the
    // command that failed; on rank 0 only
    void reportLiggghtsExit()
    {
        if (!exitReport || exitRank != 0) return;
        std::size_t error = 0;
        const std::vector<std::string> log = readLog(error);
        if (error == log.size()) return;
        std::cout.flush();
        if (!errorShown)
            std::fprintf(stderr, "\ncfdDem: LIGGGHTS stopped in DEM script %s:\n    %s\n    (full LIGGGHTS output in %s)\n",
                         exitScript.c_str(), log[error].c_str(), exitLog.c_str());
        reportFailedCommand(log, error);
    }

    // LIGGGHTS' screen without demScreen: only its ERROR and WARNING lines, to stderr at once.
    // error->one() (an error found on one rank) writes "ERROR on proc N: ..." to that
    // rank's screen alone, not to the log, and calls MPI_Abort without flushing: the
    // stream is line-buffered and passes each ERROR line on as it is completed.
    ssize_t errorLinesToStderr(void* cookie, const char* buf, size_t size)
    {
        std::string& pending = *static_cast<std::string*>(cookie);
        pending.append(buf, size);
        std::size_t eol;
        bool inError = false;       // the lines after an ERROR line in the same write: its text
        while ((eol = pending.find('\n')) != std::string::npos)
        {
            if (pending.compare(0, 5, "ERROR") == 0)
            {
                // what the solver printed before (the start-up checks) comes first
                std::cout.flush();
                std::fflush(stdout);
                std::fprintf(stderr, "\ncfdDem: LIGGGHTS stopped in DEM script %s (output in %s):\n",
                             exitScript.c_str(), exitLog.c_str());
                inError = errorShown = true;
            }
            if (inError) std::fprintf(stderr, "    %.*s\n", int(eol), pending.c_str());
            // a WARNING (e.g. the plugin's: a surface tension no liquid has, a bridge volume
            // outside the regression's range) reaches the terminal too, each text once
            else if (pending.compare(0, 7, "WARNING") == 0)
            {
                static std::set<std::string> shown;
                if (shown.insert(pending.substr(0, eol)).second)
                {
                    std::cout.flush();
                    std::fflush(stdout);
                    std::fprintf(stderr, "cfdDem: LIGGGHTS (DEM script %s): %.*s\n",
                                 exitScript.c_str(), int(eol), pending.c_str());
                }
            }
            static bool oneRankError = false;   // error->one's message: "ERROR on proc N: ... (file:line)"
            if (pending.compare(0, 13, "ERROR on proc") == 0) oneRankError = true;
            const std::string text = pending.substr(0, eol);
            const std::size_t open = text.rfind(" (");
            const bool complete = oneRankError && !text.empty() && text.back() == ')'
                && open != std::string::npos && text.find(':', open) != std::string::npos;
            pending.erase(0, eol + 1);
            // error->one() goes on to MPI_Abort, whose banner would bury the message; on a
            // single rank nothing else needs stopping: once the message is complete, end
            // here with the same status
            int ranks = 0, mpiUp = 0;
            MPI_Initialized(&mpiUp);
            if (complete && mpiUp) MPI_Comm_size(MPI_COMM_WORLD, &ranks);
            if (complete && ranks == 1)
            {
                // error->one writes nothing to the log: the command is the log's last
                if (exitLogFile) std::fflush(exitLogFile);
                std::size_t error = 0;
                const std::vector<std::string> log = readLog(error);
                if (error == log.size()) reportFailedCommand(log, error);
                std::fflush(stdout);
                std::fflush(stderr);
                std::_Exit(1);
            }
        }
        std::fflush(stderr);
        return ssize_t(size);
    }

    int closeErrorLines(void* cookie)
    {
        delete static_cast<std::string*>(cookie);
        return 0;
    }

    FILE* errorLinesStream()
    {
        cookie_io_functions_t io{nullptr, errorLinesToStderr, nullptr, closeErrorLines};
        FILE* f = fopencookie(new std::string, "w", io);
        if (f) setvbuf(f, nullptr, _IOLBF, 0);
        return f;
    }

    // the commands of a DEM script file, as read before LIGGGHTS runs it: per line, its
    // number and its words, '#' comments cut (lines without a word left out)
    std::vector<std::pair<int, std::vector<std::string>>> scriptCommands(const std::string& script)
    {
        std::vector<std::pair<int, std::vector<std::string>>> commands;
        std::ifstream in(script);
        std::string line;
        for (int n = 1; std::getline(in, line); ++n)
        {
            std::istringstream code(line.substr(0, line.find('#')));
            std::vector<std::string> w;
            for (std::string s; code >> s;) w.push_back(s);
            if (!w.empty()) commands.emplace_back(n, std::move(w));
        }
        return commands;
    }
}

int demEngine::mikamiPluginVersion()
{
#ifdef CFDDEM_HAVE_MIKAMI
    return cfddem_mikami_plugin_version();   // keeps the plugin library linked
#else
    return 0;
#endif
}

std::string demEngine::coupleEveryToken(const std::string& script)
{
    for (const auto& c : scriptCommands(script))
    {
        const std::vector<std::string>& w = c.second;
        if (w.size() >= 6 && w[0] == "fix" && w[3] == "couple/cfd" && w[4] == "couple_every")
        {
            return w[5];
        }
    }
    return "";
}

int demEngine::resolveCoupleEvery(const std::string& token) const
{
    // a literal, or a LIGGGHTS variable (${name}, $x, v_name) evaluated after the script ran
    std::string name;
    if (token.size() > 3 && token.compare(0, 2, "${") == 0 && token.back() == '}')
        name = token.substr(2, token.size() - 3);
    else if (token.size() == 2 && token[0] == '$')
        name = token.substr(1);
    else if (token.size() > 2 && token.compare(0, 2, "v_") == 0)
        name = token.substr(2);
    if (name.empty())
        return token.empty() ? -1 : std::atoi(token.c_str());
    std::vector<char> buf(name.begin(), name.end());
    buf.push_back('\0');
    const char* value = lmp_->input->variable->retrieve(buf.data());
    if (!value)
        lmp_->error->all(FLERR, ("cfdDem coupling: couple_every refers to the undefined variable " + name).c_str());
    return std::atoi(value);
}

demEngine::demEngine(const std::string& script, const std::string& logFile, bool screen,
                     const std::vector<std::string>& preamble)
{
    {
        std::ifstream probe(script);
        if (!probe.good())
        {
            throw std::runtime_error("cannot open DEM script " + script);
        }
        probe.peek();                        // a directory opens but cannot be read
        if (!probe.good())
        {
            throw std::runtime_error("cannot read DEM script " + script + " (a directory, empty or unreadable)");
        }
    }
    const std::string coupleEvery = coupleEveryToken(script);

    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised)
    {
        // serial OpenFOAM never calls MPI_Init: LIGGGHTS needs it
        MPI_Init(nullptr, nullptr);
        ownsMpi_ = true;
    }
    if (ownsMpi_)
    {
        // a serial OpenFOAM under mpirun (-parallel forgotten): every rank would be a whole
        // gas solver writing the same case folder, while LIGGGHTS split the particles
        int worldRanks = 1;
        MPI_Comm_size(MPI_COMM_WORLD, &worldRanks);
        if (worldRanks > 1)
        {
            MPI_Finalize();
            ownsMpi_ = false;
            throw launchError(serialUnderMpirun(worldRanks));
        }
    }
    MPI_Comm_dup(MPI_COMM_WORLD, &comm_);

    // LIGGGHTS starts its log afresh: the log of an earlier run in this folder (a run
    // continued or started again by hand) is kept as <log>.1, .2, ... as Allrun keeps it
    int rank = 0;
    MPI_Comm_rank(comm_, &rank);
    if (rank == 0)
    {
        std::ifstream earlier(logFile);
        if (earlier.good() && earlier.peek() != std::ifstream::traits_type::eof())
        {
            earlier.close();
            int n = 1;
            while (std::ifstream(logFile + "." + std::to_string(n)).good()) ++n;
            std::rename(logFile.c_str(), (logFile + "." + std::to_string(n)).c_str());
        }
    }
    std::vector<std::string> args{"liggghts", "-log", logFile, "-echo", "log"};
    if (!screen)
    {
        // not "none": some LIGGGHTS styles print to the screen unchecked
        args.push_back("-screen");
        args.push_back("/dev/null");
    }
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    exitLog = logFile;
    exitScript = script;
    if (!exitReport) std::atexit(reportLiggghtsExit);
    exitReport = true;
    lmp_ = new LAMMPS_NS::LAMMPS(int(argv.size()), argv.data(), comm_);
    MPI_Comm_rank(comm_, &exitRank);
    exitLogFile = lmp_->logfile;
    if (!screen)
    {
        // every rank (LIGGGHTS opens a screen on rank 0 only): ERROR lines to stderr
        // (rank 0's /dev/null is LIGGGHTS' universe screen too: both are replaced and it
        // is closed here, else each set-up afresh after a checkpoint would leak a file)
        if (FILE* errors = errorLinesStream())
        {
            FILE* old = lmp_->screen;
            if (lmp_->universe->uscreen == old) lmp_->universe->uscreen = errors;
            lmp_->screen = errors;
            if (old && old != stdout && old != stderr) std::fclose(old);
        }
    }

    mikamiPluginVersion();
    for (const std::string& line : preamble) lmp_->input->one(line.c_str());
    lmp_->input->file(script.c_str());
    coupleEvery_ = resolveCoupleEvery(coupleEvery);

    if (lmp_->atom->map_style != 1)
    {
        lmp_->error->all(FLERR, "cfdDem coupling: the DEM script needs 'atom_modify map array'");
    }
    dragforce_ = lmp_->modify->find_fix_property("dragforce", "property/atom", "vector", 0, 0, "cfdDem", false);
    Ksl_ = lmp_->modify->find_fix_property("Ksl", "property/atom", "scalar", 0, 0, "cfdDem", false);
    uf_ = lmp_->modify->find_fix_property("uf", "property/atom", "vector", 0, 0, "cfdDem", false);
    if (!dragforce_)
    {
        lmp_->error->all(FLERR, "cfdDem coupling: the DEM script needs 'fix cfd all couple/cfd couple_every N mpi' "
                                "and 'fix cfd2 all couple/cfd/force' (or couple/cfd/force/implicit)");
    }
    if (!Ksl_ != !uf_) lmp_->error->all(FLERR, "cfdDem coupling: per-atom Ksl without uf");
    // each atom's total force and torque of the last step, kept in checkpoints (restart yes)
    lmp_->input->one("fix cfdDemForce all property/atom cfdDemForce vector yes no no 0. 0. 0.");
    fStore_ = lmp_->modify->find_fix_property("cfdDemForce", "property/atom", "vector", 0, 0, "cfdDem", false);
    if (lmp_->atom->torque_flag)
    {
        lmp_->input->one("fix cfdDemTorque all property/atom cfdDemTorque vector yes no no 0. 0. 0.");
        tStore_ = lmp_->modify->find_fix_property("cfdDemTorque", "property/atom", "vector", 0, 0, "cfdDem", false);
    }
}

demEngine::~demEngine()
{
    exitReport = false;
    exitLogFile = nullptr;
    delete lmp_;
    MPI_Comm_free(&comm_);
    if (ownsMpi_)
    {
        int finalised = 0;
        MPI_Finalized(&finalised);
        if (!finalised) MPI_Finalize();
    }
}

double demEngine::timeStep() const
{
    return lmp_->update->dt;
}

long demEngine::step() const
{
    return long(lmp_->update->ntimestep);
}

bool demEngine::readsCheckpoint(const std::string& script)
{
    for (const auto& c : scriptCommands(script))
        for (const std::string& w : c.second)
            if (w.find("cfdDemRestartFile") != std::string::npos) return true;
    return false;
}

std::string demEngine::logCommand(const std::string& script)
{
    for (const auto& c : scriptCommands(script))
    {
        if (c.second[0] != "log") continue;
        std::string text;
        for (const std::string& w : c.second) text += (text.empty() ? "" : " ") + w;
        return script + ":" + std::to_string(c.first) + ": " + text;
    }
    return std::string();
}

void demEngine::writeCheckpoint(const std::string& file)
{
    LAMMPS_NS::Atom& atom = *lmp_->atom;
    double** store = fStore_->array_atom;
    for (int i = 0; i < atom.nlocal; ++i)
        for (int d = 0; d < 3; ++d) store[i][d] = atom.f[i][d];
    if (tStore_)
    {
        double** tq = tStore_->array_atom;
        for (int i = 0; i < atom.nlocal; ++i)
            for (int d = 0; d < 3; ++d) tq[i][d] = atom.torque[i][d];
    }
    command("write_restart " + file);
    // write_restart moved atoms between ranks and rebuilt the ghosts (the neighbour lists
    // are stale in parallel): the next run sets up afresh, as a run continued from here
    restore_ = true;
}

void demEngine::run(int nSteps)
{
    // no particle left anywhere (all left the domain): no state to restore, and LIGGGHTS'
    // set-up of an empty system stops ("Atom sorting has bin size = 0.0")
    if (restore_ && lmp_->atom->natoms == 0) restore_ = false;
    if (restore_)
    {
        // after a checkpoint (written here, or read by the script): set up afresh
        // (neighbour lists, ghosts, atom order), then the forces and torques of the last
        // step, which setup re-evaluates with full-step velocities (damping, implicit drag)
        // and angular velocities (tangential damping of friction contacts).  The run that
        // wrote the checkpoint does the same, so both continue from one state: a continued
        // run equals the uninterrupted one.
        // The neighbour cutoff depends on how often LIGGGHTS was initialised: the pair style
        // takes its cutoff from the contact distance factor registered so far, and wet walls
        // register theirs (larger) after it, so the first init has the pair's factor and
        // every later one the largest (Mikami: 1.3152 mm vs 1.4410 mm).  write_restart
        // initialises, so the run that wrote the checkpoint is at its second init or later:
        // initialise once more here, so that a run read from the checkpoint is too
        lmp_->init();
        lmp_->input->one("run 0");
        LAMMPS_NS::Atom& atom = *lmp_->atom;
        double** store = fStore_->array_atom;
        for (int i = 0; i < atom.nlocal; ++i)
            for (int d = 0; d < 3; ++d) atom.f[i][d] = store[i][d];
        // a checkpoint written before torques were kept holds zeros: keep setup's torques
        int haveTorque = 0;
        if (tStore_)
        {
            double** tq = tStore_->array_atom;
            for (int i = 0; i < atom.nlocal && !haveTorque; ++i)
                haveTorque = tq[i][0] != 0 || tq[i][1] != 0 || tq[i][2] != 0;
        }
        MPI_Allreduce(MPI_IN_PLACE, &haveTorque, 1, MPI_INT, MPI_MAX, comm_);
        if (haveTorque)
        {
            double** tq = tStore_->array_atom;
            for (int i = 0; i < atom.nlocal; ++i)
                for (int d = 0; d < 3; ++d) atom.torque[i][d] = tq[i][d];
        }
        restore_ = false;
        firstRun_ = false;
    }
    std::string cmd = "run " + std::to_string(nSteps);
    if (!firstRun_) cmd += " pre no post no";     // nothing changed but per-atom data
    firstRun_ = false;
    lmp_->input->one(cmd.c_str());
}

bool demEngine::couplingForcesSet() const
{
    LAMMPS_NS::Atom& atom = *lmp_->atom;
    int set = 0;
    for (int i = 0; i < atom.nlocal && !set; ++i)
    {
        for (int d = 0; d < 3; ++d)
            if (dragforce_->array_atom[i][d] != 0 || (uf_ && uf_->array_atom[i][d] != 0)) set = 1;
        if (Ksl_ && Ksl_->vector_atom[i] != 0) set = 1;
    }
    MPI_Allreduce(MPI_IN_PLACE, &set, 1, MPI_INT, MPI_MAX, comm_);
    return set != 0;
}

void demEngine::box(double lo[3], double hi[3]) const
{
    for (int d = 0; d < 3; ++d)
    {
        lo[d] = lmp_->domain->boxlo[d];
        hi[d] = lmp_->domain->boxhi[d];
    }
}

void demEngine::command(const std::string& line)
{
    lmp_->input->one(line.c_str());
}

void demEngine::densityRange(double& lo, double& hi) const
{
    LAMMPS_NS::Atom& atom = *lmp_->atom;
    double mm[2] = {1e300, 1e300};              // min density, -max density
    for (int i = 0; i < atom.nlocal; ++i)
    {
        const double r = atom.radius[i];
        if (r <= 0 || !atom.rmass) continue;
        const double rho = atom.rmass[i]/(4.0/3.0*3.14159265358979323846*r*r*r);
        mm[0] = std::min(mm[0], rho);
        mm[1] = std::min(mm[1], -rho);
    }
    MPI_Allreduce(MPI_IN_PLACE, mm, 2, MPI_DOUBLE, MPI_MIN, comm_);
    lo = mm[0];
    hi = -mm[1];
}

void demEngine::sumAll(double* a, int n) const
{
    MPI_Allreduce(MPI_IN_PLACE, a, n, MPI_DOUBLE, MPI_SUM, comm_);
}

int demEngine::gather(std::vector<double>& x, std::vector<double>& v, std::vector<double>& r)
{
    LAMMPS_NS::Atom& atom = *lmp_->atom;
    const int nlocal = atom.nlocal;
    int maxTag = 0;
    for (int i = 0; i < nlocal; ++i) maxTag = std::max(maxTag, atom.tag[i]);
    MPI_Allreduce(&maxTag, &nMax_, 1, MPI_INT, MPI_MAX, comm_);
    const int n = nMax_;

    // one reduction: x[3n] v[3n] r[n]
    buf_.assign(7*std::size_t(n), 0.0);
    double* bx = buf_.data();
    double* bv = bx + 3*std::size_t(n);
    double* br = bv + 3*std::size_t(n);
    // across a periodic boundary LIGGGHTS wraps a position only when it rebuilds
    // its neighbour lists: in between an atom may sit up to half the skin outside
    // the box.  The mesh sees it at its image inside (else it would get no fluid
    // force and no volume for those steps).
    LAMMPS_NS::Domain& domain = *lmp_->domain;
    const bool periodic = domain.xperiodic || domain.yperiodic || domain.zperiodic;
    for (int i = 0; i < nlocal; ++i)
    {
        const int k = atom.tag[i] - 1;
        double xi[3] = {atom.x[i][0], atom.x[i][1], atom.x[i][2]};
        if (periodic) domain.remap(xi);
        for (int d = 0; d < 3; ++d)
        {
            bx[3*k + d] = xi[d];
            bv[3*k + d] = atom.v[i][d];
        }
        br[k] = atom.radius[i];
    }
    if (n > 0) sumAll(buf_.data(), 7*n);
    x.assign(bx, bx + 3*std::size_t(n));
    v.assign(bv, bv + 3*std::size_t(n));
    r.assign(br, br + std::size_t(n));
    return n;
}

void demEngine::setForces
(
    const std::vector<double>& beta,
    const std::vector<double>& uf,
    const std::vector<double>& fExplicit
)
{
    const int n = nMax_;
    buf_.resize(7*std::size_t(n));
    std::copy(beta.begin(), beta.begin() + n, buf_.begin());
    std::copy(uf.begin(), uf.begin() + 3*n, buf_.begin() + n);
    std::copy(fExplicit.begin(), fExplicit.begin() + 3*n, buf_.begin() + 4*n);
    if (n > 0) sumAll(buf_.data(), 7*n);
    const double* B = buf_.data();
    const double* U = B + n;
    const double* F = B + 4*n;

    LAMMPS_NS::Atom& atom = *lmp_->atom;
    for (int i = 0; i < atom.nlocal; ++i)
    {
        const int k = atom.tag[i] - 1;
        if (k >= n) continue;
        applyForce(i, B[k], U + 3*k, F + 3*k);
    }
}

void demEngine::applyForce(int i, double beta, const double* uf, const double* fExplicit)
{
    LAMMPS_NS::Atom& atom = *lmp_->atom;
    double** drag = dragforce_->array_atom;
    if (Ksl_)
    {
        // couple/cfd/force/implicit applies Ksl (uf - v) every DEM step
        Ksl_->vector_atom[i] = beta;
        for (int d = 0; d < 3; ++d)
        {
            uf_->array_atom[i][d] = uf[d];
            drag[i][d] = fExplicit[d];
        }
    }
    else
    {
        // couple/cfd/force holds the force over the coupling interval.  The total force
        // of the interval's first half-kick (computed at the end of the last step) still
        // holds the old coupling force: replace it by the new one, so the whole interval
        // feels the new force - as after a restart, where LIGGGHTS' setup recomputes it
        for (int d = 0; d < 3; ++d)
        {
            const double fNew = beta*(uf[d] - atom.v[i][d]) + fExplicit[d];
            atom.f[i][d] += fNew - drag[i][d];
            drag[i][d] = fNew;
        }
    }
}

int demEngine::localParticles(std::vector<int>& tag, std::vector<double>& x,
                              std::vector<double>& v, std::vector<double>& r)
{
    LAMMPS_NS::Atom& atom = *lmp_->atom;
    LAMMPS_NS::Domain& domain = *lmp_->domain;
    const int n = atom.nlocal;
    const bool periodic = domain.xperiodic || domain.yperiodic || domain.zperiodic;

    // in ascending id order (as gather()'s arrays): a serial run sums exactly as allreduce
    // (the last order again when it still is one: LIGGGHTS moves atoms between ranks at
    // re-neighbouring and sorts them only every so many steps)
    bool reuse = int(order_.size()) == n;
    for (int j = 1; j < n && reuse; ++j) reuse = atom.tag[order_[j - 1]] < atom.tag[order_[j]];
    if (!reuse)
    {
        order_.resize(n);
        for (int i = 0; i < n; ++i) order_[i] = i;
        std::sort(order_.begin(), order_.end(), [&atom](int a, int b){ return atom.tag[a] < atom.tag[b]; });
    }
    tag.resize(n);
    x.resize(3*std::size_t(n));
    v.resize(3*std::size_t(n));
    r.resize(n);
    for (int j = 0; j < n; ++j)
    {
        const int i = order_[j];
        tag[j] = atom.tag[i];
        double xi[3] = {atom.x[i][0], atom.x[i][1], atom.x[i][2]};
        if (periodic) domain.remap(xi);     // as in gather()
        for (int d = 0; d < 3; ++d)
        {
            x[3*j + d] = xi[d];
            v[3*j + d] = atom.v[i][d];
        }
        r[j] = atom.radius[i];
    }

    // removed atoms: the ids that left some rank and entered none.  Only atoms that
    // changed rank (or were removed) enter the lists gathered; atoms inserted since have
    // ids above the last largest one and cannot have left anywhere
    left_.clear();
    entered_.clear();
    std::vector<int>& left = left_;
    std::vector<int>& entered = entered_;
    std::set_difference(localTags_.begin(), localTags_.end(), tag.begin(), tag.end(), std::back_inserter(left));
    std::set_difference(tag.begin(), tag.end(), localTags_.begin(), localTags_.end(), std::back_inserter(entered));
    entered.erase(std::remove_if(entered.begin(), entered.end(), [this](int t){ return t > localMaxTag_; }), entered.end());
    auto allgather = [this](const std::vector<int>& mine)
    {
        int size = 0;
        MPI_Comm_size(comm_, &size);
        std::vector<int> counts(size), displ(size, 0);
        int m = int(mine.size());
        MPI_Allgather(&m, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_);
        for (int p = 1; p < size; ++p) displ[p] = displ[p - 1] + counts[p - 1];
        std::vector<int> all(displ.back() + counts.back());
        MPI_Allgatherv(mine.data(), m, MPI_INT, all.data(), counts.data(), displ.data(), MPI_INT, comm_);
        std::sort(all.begin(), all.end());
        return all;
    };
    const std::vector<int> allLeft = allgather(left), allEntered = allgather(entered);
    departed_.clear();
    std::set_difference(allLeft.begin(), allLeft.end(), allEntered.begin(), allEntered.end(), std::back_inserter(departed_));
    localTags_.assign(tag.begin(), tag.end());
    int maxTag = localTags_.empty() ? 0 : localTags_.back();
    MPI_Allreduce(&maxTag, &localMaxTag_, 1, MPI_INT, MPI_MAX, comm_);
    return n;
}

int demEngine::nLocal() const
{
    return lmp_->atom->nlocal;
}

void demEngine::setLocalForces(const double* beta, const double* uf, const double* fExplicit)
{
    LAMMPS_NS::Atom& atom = *lmp_->atom;
    for (int j = 0; j < atom.nlocal && j < int(order_.size()); ++j)
    {
        applyForce(order_[j], beta[j], uf + 3*std::size_t(j), fExplicit + 3*std::size_t(j));
    }
}

} // namespace cfdDemLiggghts
