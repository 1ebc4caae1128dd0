// exchange manyToMany: each rank's atoms to the ranks whose sub-mesh they reach, the
// owners' forces back (coupling/exchange/particleExchange.h for the routes), and the
// per-rank figures of either exchange.
#include "liggghtsCoupling.H"
#include "demEngine.h"
#include "particleExchange.h"
#include "OFstream.H"
#include <algorithm>

namespace
{
    template<class T>
    Foam::scalar bytes(const std::vector<T>& v) { return Foam::scalar(v.capacity()*sizeof(T)); }

    // what travels with each particle to a CFD rank: id, x, v, r, counted there
    constexpr int nSend = 9;
    // what comes back from its owner: beta, uf, explicit force
    constexpr int nForce = 7;
}

void Foam::cfdDem::liggghtsCoupling::receiveParticles()
{
    const int nLocal = dem_->localParticles(localTag_, localX_, localV_, localR_);

    // the halo: a particle matters to a rank that its volume reaches (divided: one
    // radius) and, for the guard's overlap check, to the ranks within 2 r_max, where a
    // particle it may touch has its centre
    scalar rMax = 0;
    for (int i = 0; i < nLocal; ++i) if (std::isfinite(localR_[i])) rMax = max(rMax, localR_[i]);
    reduce(rMax, maxOp<scalar>());
    localHalo_.resize(nLocal);
    for (int i = 0; i < nLocal; ++i)
    {
        scalar h = voidage_->centreOnly() ? 0 : localR_[i];
        if (guard_.active()) h = max(h, 2*rMax);
        localHalo_[i] = h;
    }
    router_->route(nLocal, localX_.data(), localHalo_.data());

    const int nE = router_->nEntries();
    sendBuf_.resize(std::size_t(nSend)*nE);
    for (int e = 0; e < nE; ++e)
    {
        const int i = router_->entryLocal(e);
        double* b = &sendBuf_[std::size_t(nSend)*e];
        b[0] = localTag_[i];
        for (int d = 0; d < 3; ++d)
        {
            b[1 + d] = localX_[3*i + d];
            b[4 + d] = localV_[3*i + d];
        }
        b[7] = localR_[i];
        b[8] = router_->entryPrimary(e) ? 1 : 0;
    }
    router_->forwardEntries(sendBuf_.data(), nSend, recvBuf_);

    const label m = router_->nReceived();
    P_.distributed = true;
    P_.n = m;
    P_.x.resize(3*std::size_t(m));
    P_.v.resize(3*std::size_t(m));
    P_.r.resize(m);
    P_.tag.resize(m);
    P_.primary.resize(m);
    P_.cell.setSize(m);
    P_.cell = -1;           // located below (the guard looks at the particles first)
    label live = 0;
    for (label i = 0; i < m; ++i)
    {
        const double* b = &recvBuf_[std::size_t(nSend)*i];
        P_.tag[i] = label(b[0]);
        for (direction d = 0; d < 3; ++d)
        {
            P_.x[3*i + d] = b[1 + d];
            P_.v[3*i + d] = b[4 + d];
        }
        P_.r[i] = b[7];
        P_.primary[i] = b[8] > 0.5;
        if (P_.primary[i] && P_.r[i] > 0) ++live;
    }
    nLive_ = returnReduce(live, sumOp<label>());
    const std::vector<int>& gone = dem_->departed();
    P_.gone.setSize(label(gone.size()));
    forAll(P_.gone, k) P_.gone[k] = gone[k];
}

void Foam::cfdDem::liggghtsCoupling::locateReceived()
{
    const label m = P_.n;
    if (locate_.structured())
    {
        // a lattice: the cell from the position alone, no seed
        for (label i = 0; i < m; ++i)
        {
            P_.cell[i] = P_.r[i] > 0 ? locate_.find(P_.position(i)) : -1;
        }
    }
    else
    {
        // seeds: each received particle's cell of the last exchange, by id
        std::vector<std::pair<label, label>> seeds;
        seeds.reserve(m);
        for (label i = 0; i < m; ++i)
        {
            label seed = -1;
            auto it = std::lower_bound(seeds_.begin(), seeds_.end(), std::make_pair(P_.tag[i], label(-1)));
            if (it != seeds_.end() && it->first == P_.tag[i]) seed = it->second;
            P_.cell[i] = P_.r[i] > 0 ? locate_.find(P_.position(i), seed) : -1;
            if (P_.cell[i] >= 0) seeds.emplace_back(P_.tag[i], P_.cell[i]);
        }
        std::sort(seeds.begin(), seeds.end());
        seeds_.swap(seeds);
    }

    // one owner per particle: its DEM rank hears which ranks found the centre and picks
    // the lowest (a centre on a processor face is found by both sides)
    std::vector<double>& found = recvBuf_;
    std::vector<double>& answers = sendBuf_;
    found.resize(m);
    for (label i = 0; i < m; ++i) found[i] = P_.cell[i] >= 0;
    router_->reverse(found.data(), 1, answers);
    const int nLocal = int(localTag_.size());
    ownerEntry_.assign(nLocal, -1);
    for (int e = 0; e < router_->nEntries(); ++e)
    {
        const int i = router_->entryLocal(e);
        if (answers[e] > 0.5 && ownerEntry_[i] < 0) ownerEntry_[i] = e;   // entries: ranks ascending
    }
    std::vector<double>& isOwner = sendBuf_;
    std::vector<double>& owned = recvBuf_;
    isOwner.resize(router_->nEntries());
    for (int e = 0; e < router_->nEntries(); ++e) isOwner[e] = ownerEntry_[router_->entryLocal(e)] == e;
    router_->forwardEntries(isOwner.data(), 1, owned);
    for (label i = 0; i < m; ++i)
    {
        if (owned[i] < 0.5) P_.cell[i] = -1;     // a halo copy: volume only
    }

    // outside the mesh: no rank found the centre; counted by the DEM rank holding it
    labelList lost;
    for (int i = 0; i < nLocal; ++i)
    {
        if (ownerEntry_[i] < 0 && localR_[i] > 0) lost.append(localTag_[i]);
    }
    const label nLost = returnReduce(lost.size(), sumOp<label>());
    if (nLost != nLost_)
    {
        // the report's first ids: the lowest ten of each rank, merged
        List<labelList> all(Pstream::nProcs());
        all[Pstream::myProcNo()] = SubList<label>(lost, min(lost.size(), label(10)));
        Pstream::gatherList(all);
        Pstream::scatterList(all);
        labelList ids;
        for (const labelList& l : all) ids.append(l);
        Foam::sort(ids);
        reportLost(nLost, ids);
    }
}

Foam::label Foam::cfdDem::liggghtsCoupling::demOwnedHere() const
{
    if (!router_) return -1;
    label here = 0;
    forAll(ownerEntry_, i)
    {
        const int e = ownerEntry_[i];
        here += e >= 0 && router_->entryRank(e) == Pstream::myProcNo();
    }
    return here;
}

void Foam::cfdDem::liggghtsCoupling::sumFound(scalarField& found)
{
    // each rank's fraction back to the particle's DEM rank, the sum to every rank holding it
    router_->reverse(found.cdata(), 1, sendBuf_);
    std::vector<double>& total = perLocal_;
    total.assign(localTag_.size(), 0.0);
    for (int e = 0; e < router_->nEntries(); ++e) total[router_->entryLocal(e)] += sendBuf_[e];
    sendBuf_.resize(router_->nEntries());
    for (int e = 0; e < router_->nEntries(); ++e) sendBuf_[e] = total[router_->entryLocal(e)];
    router_->forwardEntries(sendBuf_.data(), 1, recvBuf_);
    forAll(found, i) found[i] = recvBuf_[i];
}

void Foam::cfdDem::liggghtsCoupling::returnForces()
{
    const label m = P_.n;
    std::vector<double>& out = recvBuf_;
    std::vector<double>& answers = sendBuf_;
    out.assign(std::size_t(nForce)*m, 0.0);
    for (label i = 0; i < m; ++i)
    {
        if (P_.cell[i] < 0) continue;           // not the owner: zeros, never used
        double* f = &out[std::size_t(nForce)*i];
        f[0] = beta_[i];
        for (direction d = 0; d < 3; ++d)
        {
            f[1 + d] = uf_[3*i + d];
            f[4 + d] = fExpl_[3*i + d];
        }
    }
    router_->reverse(out.data(), nForce, answers);
    // each atom's force from its owner (none: outside the mesh, no force)
    const int nLocal = int(localTag_.size());
    fLocal_.assign(std::size_t(nForce)*nLocal, 0.0);
    double* b = fLocal_.data();
    double* u = b + nLocal;
    double* fx = u + 3*std::size_t(nLocal);
    for (int i = 0; i < nLocal; ++i)
    {
        const int e = ownerEntry_[i];
        if (e < 0) continue;
        const double* f = &answers[std::size_t(nForce)*e];
        b[i] = f[0];
        for (int d = 0; d < 3; ++d)
        {
            u[3*i + d] = f[1 + d];
            fx[3*i + d] = f[4 + d];
        }
    }
    dem_->setLocalForces(b, u, fx);
}

Foam::scalar Foam::cfdDem::liggghtsCoupling::exchangeMemory() const
{
    // the particle arrays the coupling holds (received set or all N) and the buffers
    scalar mem = bytes(P_.x) + bytes(P_.v) + bytes(P_.r) + bytes(P_.tag) + bytes(P_.primary)
               + scalar(P_.cell.size()*sizeof(label)) + bytes(beta_) + bytes(uf_) + bytes(fExpl_)
               + dem_->bufferBytes();
    if (router_)
    {
        mem += router_->memory() + bytes(localTag_) + bytes(localX_) + bytes(localV_) + bytes(localR_)
             + bytes(localHalo_) + bytes(sendBuf_) + bytes(recvBuf_) + bytes(ownerEntry_)
             + bytes(seeds_) + bytes(perLocal_) + bytes(fLocal_);
    }
    else
    {
        mem += scalar(seed_.size()*sizeof(label));
    }
    return mem;
}

void Foam::cfdDem::liggghtsCoupling::record(label weighed)
{
    stats_.memory = max(stats_.memory, exchangeMemory());
    const timing last = stats_.last;
    stats_.last = time_;
    if (!started_)
    {
        if (router_) router_->resetTraffic();
        return;                                 // the start-up exchange
    }
    stats_.time.exchange += time_.exchange - last.exchange;
    stats_.time.locate += time_.locate - last.locate;
    stats_.time.voidage += time_.voidage - last.voidage;
    stats_.time.force += time_.force - last.force;
    stats_.time.dem += time_.dem - last.dem;
    stats_.time.cfd += time_.cfd - last.cfd;
    label located = 0;
    for (label i = 0; i < P_.n; ++i) located += P_.cell[i] >= 0;
    stats_.received += router_ ? P_.n : nLive_;
    stats_.located += located;
    stats_.weighed += weighed;
    stats_.demLocal += dem_->nLocal();
    stats_.demOwnedHere += max(demOwnedHere(), label(0));
    if (router_)
    {
        stats_.bytesSent += router_->bytesSent();
        stats_.bytesReceived += router_->bytesReceived();
        router_->resetTraffic();
    }
    else if (Pstream::parRun())
    {
        // the arrays this rank all-reduces with every other (the payload it contributes
        // and gets back; the reduction algorithm moves about twice that over the network):
        // 7 N doubles each way, the N owner labels, the N found fractions (divided)
        const scalar N = P_.n;
        scalar bytes = 2*7*N*sizeof(double) + N*sizeof(label);
        if (!voidage_->centreOnly()) bytes += N*sizeof(scalar);
        stats_.bytesSent += bytes;
        stats_.bytesReceived += bytes;
    }
    ++stats_.couplings;
}

void Foam::cfdDem::liggghtsCoupling::reportExchange() const
{
    const label nc = max(stats_.couplings, label(1));
    // per rank and coupling: the figures, then the phases [s] (a rank waiting for another
    // shows the wait in the phase where the two next meet)
    const scalarList mine
    ({
        stats_.received/nc, stats_.located/nc, stats_.weighed/nc, stats_.demLocal/nc,
        stats_.demOwnedHere/nc, stats_.bytesSent/nc, stats_.bytesReceived/nc, stats_.memory,
        stats_.time.exchange/nc, stats_.time.locate/nc, stats_.time.voidage/nc, stats_.time.force/nc,
        stats_.time.dem/nc, stats_.time.cfd/nc, scalar(mesh_.nCells())
    });
    const wordList names
    ({
        "received", "located", "weighed", "demLocal", "demOwnedHere", "bytesSent", "bytesReceived",
        "memoryBytes", "exchangeTime", "locateTime", "voidageTime", "forceTime", "demTime", "cfdTime", "cells"
    });
    // demOwnedHere has no meaning for allreduce (every rank holds every particle): left out
    const label skip = router_ ? -1 : names.find("demOwnedHere");
    List<scalarList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = mine;
    Pstream::gatherList(all);
    if (!Pstream::master()) return;

    const word mode(exchangeType_ == exchangeType::manyToMany ? "manyToMany" : "allreduce");
    Info<< "cfdDem exchange " << mode << ", per rank and coupling (min / mean / max over "
        << Pstream::nProcs() << " ranks, " << stats_.couplings << " couplings after the start-up one, "
        << nLive_ << " particles):" << nl;
    auto mmm = [&all](label k, scalar& lo, scalar& mean, scalar& hi)
    {
        lo = GREAT; hi = -GREAT; mean = 0;
        for (const scalarList& r : all) { lo = min(lo, r[k]); hi = max(hi, r[k]); mean += r[k]; }
        mean /= all.size();
    };
    forAll(names, k)
    {
        if (k == skip) continue;
        scalar lo, mean, hi;
        mmm(k, lo, mean, hi);
        const bool time = names[k].endsWith("Time");
        const scalar s = time ? 1e3 : 1;
        Info<< "    " << names[k] << (time ? " [ms]" : "") << ' ' << lo*s << " / " << mean*s << " / " << hi*s << nl;
    }

    const fileName dir(mesh_.time().globalPath()/"postProcessing");
    mkDir(dir);
    OFstream os(dir/"exchange.json");
    os.precision(10);
    os  << "{\n  \"exchange\": \"" << mode << "\",\n  \"ranks\": " << Pstream::nProcs()
        << ",\n  \"couplings\": " << stats_.couplings << ",\n  \"particles\": " << nLive_
        << ",\n  \"perCoupling\": \"counts, bytes and times [s] per coupling, memory the largest\""
        << ",\n  \"perRank\": {";
    bool first = true;
    forAll(names, k)
    {
        if (k == skip) continue;
        os  << (first ? "" : ",") << "\n    \"" << names[k] << "\": [";
        first = false;
        forAll(all, p) os << (p ? ", " : "") << all[p][k];
        os  << "]";
    }
    os  << "\n  }\n}\n";
}
