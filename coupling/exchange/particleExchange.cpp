// The many-to-many particle exchange: MPI and std only.
#include "particleExchange.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cfdDemExchange
{

namespace
{
    template<class T>
    double bytesOf(const std::vector<T>& v) { return double(v.capacity())*sizeof(T); }

    // squared distance from x to the box (0 inside)
    double dist2(const double* x, const double* box)
    {
        double s = 0;
        for (int d = 0; d < 3; ++d)
        {
            const double below = box[d] - x[d], above = x[d] - box[3 + d];
            if (below > 0) s += below*below;
            else if (above > 0) s += above*above;
        }
        return s;
    }
}

particleExchange::particleExchange(MPI_Comm comm, const double lo[3], const double hi[3])
:
    comm_(comm)
{
    MPI_Comm_rank(comm_, &rank_);
    MPI_Comm_size(comm_, &size_);
    double mine[6] = {lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]};
    boxes_.resize(6*std::size_t(size_));
    MPI_Allgather(mine, 6, MPI_DOUBLE, boxes_.data(), 6, MPI_DOUBLE, comm_);
    sendCount_.assign(size_, 0);
    recvCount_.assign(size_, 0);
    sendDispl_.assign(size_, 0);
    recvDispl_.assign(size_, 0);
    for (auto& c : kCount_) c.assign(size_, 0);
}

void particleExchange::buildMap(double halo)
{
    // bins over the union of the non-empty boxes grown by the halo
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (int p = 0; p < size_; ++p)
    {
        const double* b = &boxes_[6*p];
        if (b[0] > b[3]) continue;
        for (int d = 0; d < 3; ++d)
        {
            lo[d] = std::min(lo[d], b[d] - halo);
            hi[d] = std::max(hi[d], b[3 + d] + halo);
        }
    }
    if (lo[0] > hi[0])
    {
        for (int d = 0; d < 3; ++d) { lo[d] = 0; hi[d] = 1; }
    }
    // about 8 bins per rank, cubic as far as the extent allows
    const double target = std::min(8.0*size_, double(1 << 20));
    double span[3], vol = 1;
    for (int d = 0; d < 3; ++d)
    {
        span[d] = std::max(hi[d] - lo[d], 1e-300);
        vol *= span[d];
    }
    const double edge = std::cbrt(vol/target);
    for (int d = 0; d < 3; ++d)
    {
        nb_[d] = std::max(1, std::min(1024, int(std::ceil(span[d]/std::max(edge, 1e-300)))));
        lo_[d] = lo[d];
        h_[d] = span[d]/nb_[d];
    }
    const long nBins = long(nb_[0])*nb_[1]*nb_[2];
    std::vector<std::vector<int>> lists(nBins);
    for (int p = 0; p < size_; ++p)
    {
        const double* b = &boxes_[6*p];
        if (b[0] > b[3]) continue;
        int i0[3], i1[3];
        for (int d = 0; d < 3; ++d)
        {
            i0[d] = std::max(0, std::min(nb_[d] - 1, int(std::floor((b[d] - halo - lo_[d])/h_[d]))));
            i1[d] = std::max(0, std::min(nb_[d] - 1, int(std::floor((b[3 + d] + halo - lo_[d])/h_[d]))));
        }
        for (int k = i0[2]; k <= i1[2]; ++k)
            for (int j = i0[1]; j <= i1[1]; ++j)
                for (int i = i0[0]; i <= i1[0]; ++i)
                    lists[(long(k)*nb_[1] + j)*nb_[0] + i].push_back(p);
    }
    binStart_.assign(nBins + 1, 0);
    binRanks_.clear();
    for (long b = 0; b < nBins; ++b)
    {
        binRanks_.insert(binRanks_.end(), lists[b].begin(), lists[b].end());
        binStart_[b + 1] = int(binRanks_.size());
    }
    mapHalo_ = halo;
}

void particleExchange::route(int n, const double* x, const double* halo)
{
    double hMax = 0;
    for (int i = 0; i < n; ++i)
        if (std::isfinite(halo[i])) hMax = std::max(hMax, halo[i]);
    MPI_Allreduce(MPI_IN_PLACE, &hMax, 1, MPI_DOUBLE, MPI_MAX, comm_);
    if (hMax > mapHalo_) buildMap(1.25*hMax);     // a margin: not rebuilt for every small growth

    // the destinations of each particle, ascending (the bin lists are)
    std::vector<int>& start = start_;
    std::vector<int>& dest = dest_;
    std::vector<int>& primary = primary_;
    start.assign(n + 1, 0);
    dest.clear();
    primary.clear();
    dest.reserve(std::size_t(n) + n/8 + 16);
    primary.reserve(std::size_t(n));
    std::fill(sendCount_.begin(), sendCount_.end(), 0);
    for (int i = 0; i < n; ++i)
    {
        const double* xi = x + 3*std::size_t(i);
        int centreRank = -1;
        const std::size_t first = dest.size();
        bool inside = std::isfinite(xi[0]) && std::isfinite(xi[1]) && std::isfinite(xi[2]);
        long ijk[3] = {0, 0, 0};
        for (int d = 0; d < 3 && inside; ++d)
        {
            const double s = std::floor((xi[d] - lo_[d])/h_[d]);
            inside = s >= 0 && s < nb_[d];
            ijk[d] = long(s);
        }
        if (inside)
        {
            const long b = (ijk[2]*nb_[1] + ijk[1])*nb_[0] + ijk[0];
            const double r2 = halo[i] > 0 ? halo[i]*halo[i] : 0;
            for (int k = binStart_[b]; k < binStart_[b + 1]; ++k)
            {
                const int p = binRanks_[k];
                const double s = dist2(xi, &boxes_[6*p]);
                if (s == 0 && centreRank < 0) centreRank = p;
                if (s == 0 || s < r2) dest.push_back(p);
            }
        }
        // counted once: by the lowest rank whose box holds the centre, else (outside the
        // mesh, non-finite) by this rank, which then receives it too
        const int prim = centreRank >= 0 ? centreRank : rank_;
        if (std::find(dest.begin() + first, dest.end(), prim) == dest.end())
        {
            dest.insert(std::upper_bound(dest.begin() + first, dest.end(), prim), prim);
        }
        primary.push_back(prim);
        start[i + 1] = int(dest.size());
        for (std::size_t e = first; e < dest.size(); ++e) ++sendCount_[dest[e]];
    }

    // entries grouped by rank (counting sort, local order kept within a rank)
    sendDispl_[0] = 0;
    for (int p = 1; p < size_; ++p) sendDispl_[p] = sendDispl_[p - 1] + sendCount_[p - 1];
    const int nEntries = int(dest.size());
    entryLocal_.resize(nEntries);
    entryRank_.resize(nEntries);
    entryPrimary_.resize(nEntries);
    std::vector<int>& fill = fill_;
    fill = sendDispl_;
    for (int i = 0; i < n; ++i)
    {
        for (int e = start[i]; e < start[i + 1]; ++e)
        {
            const int p = dest[e];
            const int at = fill[p]++;
            entryLocal_[at] = i;
            entryRank_[at] = p;
            entryPrimary_[at] = p == primary[i];
        }
    }
    MPI_Alltoall(sendCount_.data(), 1, MPI_INT, recvCount_.data(), 1, MPI_INT, comm_);
    recvDispl_[0] = 0;
    for (int p = 1; p < size_; ++p) recvDispl_[p] = recvDispl_[p - 1] + recvCount_[p - 1];
    bytesSent_ += double(sizeof(int))*(size_ - 1);
    bytesReceived_ += double(sizeof(int))*(size_ - 1);
}

void particleExchange::alltoallv(const double* send, int k, std::vector<double>& recv, bool reverse)
{
    const std::vector<int>& sc = reverse ? recvCount_ : sendCount_;
    const std::vector<int>& rc = reverse ? sendCount_ : recvCount_;
    std::vector<int>& sck = kCount_[0];
    std::vector<int>& sdk = kCount_[1];
    std::vector<int>& rck = kCount_[2];
    std::vector<int>& rdk = kCount_[3];
    long sTotal = 0, rTotal = 0;
    for (int p = 0; p < size_; ++p)
    {
        sck[p] = k*sc[p];
        rck[p] = k*rc[p];
        sdk[p] = int(sTotal);
        rdk[p] = int(rTotal);
        sTotal += sck[p];
        rTotal += rck[p];
        if (p != rank_)
        {
            bytesSent_ += double(sizeof(double))*sck[p];
            bytesReceived_ += double(sizeof(double))*rck[p];
        }
    }
    recv.resize(std::size_t(rTotal));
    MPI_Alltoallv(send, sck.data(), sdk.data(), MPI_DOUBLE,
                  recv.data(), rck.data(), rdk.data(), MPI_DOUBLE, comm_);
}

void particleExchange::forward(const double* local, int k, std::vector<double>& received)
{
    const std::size_t e = entryLocal_.size();
    sbuf_.resize(k*e);
    for (std::size_t j = 0; j < e; ++j)
    {
        const double* src = local + std::size_t(k)*entryLocal_[j];
        std::copy(src, src + k, sbuf_.begin() + k*j);
    }
    alltoallv(sbuf_.data(), k, received, false);
}

void particleExchange::forwardEntries(const double* entries, int k, std::vector<double>& received)
{
    alltoallv(entries, k, received, false);
}

void particleExchange::reverse(const double* received, int k, std::vector<double>& answers)
{
    alltoallv(received, k, answers, true);
}

double particleExchange::memory() const
{
    double m = bytesOf(boxes_) + bytesOf(binStart_) + bytesOf(binRanks_)
             + bytesOf(sendCount_)*4 + bytesOf(entryLocal_) + bytesOf(entryRank_)
             + bytesOf(entryPrimary_) + bytesOf(sbuf_) + bytesOf(rbuf_)
             + bytesOf(start_) + bytesOf(dest_) + bytesOf(primary_) + bytesOf(fill_);
    for (const auto& c : kCount_) m += bytesOf(c);
    return m;
}

} // namespace cfdDemExchange
