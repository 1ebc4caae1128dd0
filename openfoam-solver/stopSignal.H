// SIGTERM (a cluster's time limit, kill, Allrun stopped) ends the solver as before, but
// first says in its log which checkpoint the run can continue from: the last time folder
// whose gas fields and particle restart are both written. Only async-signal-safe calls in
// the handler: the line is made when a checkpoint completes, and written there with write(2)
#ifndef cfdDem_stopSignal_H
#define cfdDem_stopSignal_H

#include <csignal>
#include <cstdio>
#include <cstring>
#include <unistd.h>

namespace Foam
{
namespace cfdDem
{
namespace stopSignal
{

static char line[640] = "";
static volatile std::size_t length = 0;

inline void handler(int sig)
{
    const ssize_t n = ::write(STDERR_FILENO, line, length);
    (void)n;
    std::signal(sig, SIG_DFL);
    std::raise(sig);                  // the same end as without the handler (exit 143)
}

inline void checkpointWritten(const char* timeName)
{
    char next[sizeof line];
    const int n = timeName
      ? std::snprintf
        (
            next, sizeof next,
            "\ncfdDem: stopped by SIGTERM; the last checkpoint of this run is time %s: continue"
            " from it (the cases' ./Allrun --continue, or cfdDemFoam with startFrom latestTime)\n",
            timeName
        )
      : std::snprintf
        (
            next, sizeof next, "\ncfdDem: stopped by SIGTERM before the first checkpoint: start the run again\n"
        );
    if (n <= 0 || std::size_t(n) >= sizeof next) return;
    length = 0;                       // a signal between the two copies writes nothing
    std::memcpy(line, next, std::size_t(n) + 1);
    length = std::size_t(n);
}

// on the first rank only (mpirun passes the signal to every rank); a run continued from a
// checkpoint can go on from it until it writes the next
inline void install(bool master, const char* startTimeName, bool fromCheckpoint)
{
    if (!master) return;
    checkpointWritten(fromCheckpoint ? startTimeName : nullptr);
    std::signal(SIGTERM, handler);
}

} // namespace stopSignal
} // namespace cfdDem
} // namespace Foam

#endif
