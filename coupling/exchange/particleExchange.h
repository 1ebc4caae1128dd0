/*---------------------------------------------------------------------------*\
    cfdDem: particleExchange  (exchange manyToMany;)

    Each DEM rank sends each of its local particles only to the CFD ranks that
    need it, with MPI_Alltoallv over the solver's ranks:
      - the ranks whose (slightly grown) sub-mesh bounding box holds the centre
        (one of them, found by locate, owns the particle and computes its force);
      - the ranks whose box the particle's reach (halo) overlaps, which only add
        volume (divided voidage) or see it as a neighbour (the guard's overlaps).
    Replies (centre found, volume found, forces) travel the same routes back, so a
    DEM rank gets for each of its particles the answer of every rank it sent it to.

    The processor map is a uniform grid of bins over the CFD ranks' boxes; each bin
    lists the ranks whose box, grown by the largest halo, overlaps it.  The boxes
    are those of the (static) mesh: the map is rebuilt only when the halo grows
    (larger particles inserted).  Which DEM rank holds a particle does not enter
    the map: the routes are recomputed from the positions at every coupling, so a
    LIGGGHTS re-balance or a particle crossing a processor boundary needs nothing.

    MPI and std only (no OpenFOAM, no LIGGGHTS headers).
\*---------------------------------------------------------------------------*/
#ifndef cfdDem_particleExchange_h
#define cfdDem_particleExchange_h

#include <mpi.h>
#include <vector>

namespace cfdDemExchange
{

class particleExchange
{
    MPI_Comm comm_;
    int rank_ = 0, size_ = 1;
    std::vector<double> boxes_;             // 6 per rank: lo xyz, hi xyz of its cells

    // processor map
    double lo_[3] = {0, 0, 0}, h_[3] = {1, 1, 1};
    int nb_[3] = {1, 1, 1};
    std::vector<int> binStart_, binRanks_;
    double mapHalo_ = -1;                   // halo the map was built for [m]

    // routes of the last send: entries grouped by destination rank, ascending
    std::vector<int> sendCount_, sendDispl_, recvCount_, recvDispl_;
    std::vector<int> entryLocal_;           // local particle of each sent entry
    std::vector<int> entryRank_;            // its destination rank
    std::vector<char> entryPrimary_;        // the one rank that counts it
    std::vector<double> sbuf_, rbuf_;
    std::vector<int> start_, dest_, primary_, fill_;   // route()'s scratch, kept
    std::vector<int> kCount_[4];            // scaled counts/displacements, scratch

    double bytesSent_ = 0, bytesReceived_ = 0;  // since the last resetTraffic()

    void buildMap(double halo);
    void alltoallv(const double* send, int k, std::vector<double>& recv, bool reverse);

public:

    //- Collective: every rank gives its CFD sub-mesh box (empty: lo > hi)
    particleExchange(MPI_Comm comm, const double lo[3], const double hi[3]);
    particleExchange(const particleExchange&) = delete;
    particleExchange& operator=(const particleExchange&) = delete;

    //- Collective: routes for n local particles at x[3n], each with its halo[n] [m]
    //  (the distance beyond its centre at which it still matters to a rank).  A
    //  particle in no rank's box (outside the mesh, or non-finite) goes to this rank
    //  alone, so it is counted once and reported.
    void route(int n, const double* x, const double* halo);

    //- Collective: k doubles per local particle (local[k n]) to every rank on its
    //  route; received[k m], m = nReceived(), grouped by source rank
    void forward(const double* local, int k, std::vector<double>& received);

    //- Collective: k doubles per sent entry (entries[k nEntries()]) to the entry's rank
    void forwardEntries(const double* entries, int k, std::vector<double>& received);

    //- Collective: k doubles per received particle back to its DEM rank; answers[k e]
    //  per sent entry, e = nEntries()
    void reverse(const double* received, int k, std::vector<double>& answers);

    int nReceived() const { return recvDispl_.empty() ? 0 : recvDispl_.back() + recvCount_.back(); }
    int nEntries() const { return int(entryLocal_.size()); }
    //- local particle and destination rank of sent entry e (a particle's entries
    //  are in ascending rank order, each particle once per rank)
    int entryLocal(int e) const { return entryLocal_[e]; }
    int entryRank(int e) const { return entryRank_[e]; }
    bool entryPrimary(int e) const { return entryPrimary_[e] != 0; }

    //- Bytes sent / received by this rank since the last reset (payload of the
    //  point-to-point messages, counts included)
    double bytesSent() const { return bytesSent_; }
    double bytesReceived() const { return bytesReceived_; }
    void resetTraffic() { bytesSent_ = bytesReceived_ = 0; }
    //- Memory held by the exchange [bytes]: buffers, routes, the processor map
    double memory() const;
};

} // namespace cfdDemExchange

#endif
