#include "couplingGuard.H"
#include "checkedEntry.H"
#include "fvcSurfaceIntegrate.H"
#include "surfaceInterpolate.H"
#include <algorithm>
#include <utility>
#include <cmath>

const char* const Foam::cfdDem::couplingGuard::quantityNames[] =
{
    "none",
    "NaN/Inf particle position",
    "NaN/Inf particle velocity",
    "NaN/Inf or non-positive particle radius",
    "NaN/Inf drag coefficient beta",
    "NaN/Inf voidfraction",
    "NaN/Inf Ksl",
    "NaN/Inf Us",
    "NaN/Inf gas velocity U",
    "NaN/Inf pressure p",
    "overlap / smaller radius",
    "particle CFL",
    "fluid CFL",
    "kinetic energy jump (E now / E before)"
};

namespace
{
    enum : Foam::label
    {
        NONE, NAN_X, NAN_V, NAN_R, NAN_BETA, NAN_EPS, NAN_KSL, NAN_US, NAN_U, NAN_P,
        OVERLAP, PCFL, FCFL, KEJUMP
    };

    bool finite3(const double* a) { return std::isfinite(a[0] + a[1] + a[2]); }

    void worse(Foam::cfdDem::couplingGuard::finding& f, const Foam::cfdDem::couplingGuard::finding& g)
    {
        if (g.severity() > f.severity()) f = g;
    }
}

Foam::scalar Foam::cfdDem::couplingGuard::finding::severity() const
{
    if (what == NONE) return 0;
    if (!finite) return GREAT;
    return limit > 0 ? value/limit : GREAT;
}

Foam::cfdDem::couplingGuard::couplingGuard(const dictionary& couplingDict, const fvMesh& mesh)
:
    mesh_(mesh),
    active_(true),
    maxOverlap_(0.3),
    maxCFL_(1),
    maxKEJump_(1e3)
{
    if (couplingDict.found("guard", keyType::LITERAL) && !couplingDict.isDict("guard", keyType::LITERAL))
    {
        // guard off; would be ignored: the guard stays on
        FatalIOErrorInFunction(couplingDict)
            << "Entry 'guard' must be a dictionary, e.g. guard { active false; } or"
            << " guard { maxCFL 0.8; }" << exit(FatalIOError);
    }
    const dictionary* g = couplingDict.findDict("guard");
    if (!g) return;
    for (const entry& e : *g)
    {
        static const wordList known{"active", "maxOverlapFraction", "maxCFL", "maxKineticEnergyJump"};
        if (!known.found(e.keyword()))
        {
            FatalIOErrorInFunction(*g)
                << "Unknown entry 'guard." << e.keyword() << "' in " << couplingDict.name()
                << "; known: " << known << exit(FatalIOError);
        }
    }
    active_ = g->getOrDefault<Switch>("active", true);
    maxOverlap_ = checkedEntry<scalar>(*g, "maxOverlapFraction", maxOverlap_, [](scalar x){ return x > 0; }, "> 0 (of the smaller radius)");
    maxCFL_ = checkedEntry<scalar>(*g, "maxCFL", maxCFL_, [](scalar x){ return x > 0; }, "> 0");
    maxKEJump_ = checkedEntry<scalar>(*g, "maxKineticEnergyJump", maxKEJump_, [](scalar x){ return x > 1; }, "> 1 (E now / E before)");
}

// * * * * * * * * * * * * * * * * * Checks * * * * * * * * * * * * * * * * //

void Foam::cfdDem::couplingGuard::particleValues
(
    const particleCloud& P,
    const std::vector<double>& beta,
    finding& f
) const
{
    const scalar dt = mesh_.time().deltaTValue();
    const scalarField& V = mesh_.V();
    for (label i = 0; i < P.n && f.finite; ++i)
    {
        const double r = P.r[i];
        if (r == 0) continue;                               // unused id
        finding g;
        g.particle = P.id(i);
        g.finite = false;
        if (!finite3(&P.x[3*i])) g.what = NAN_X;
        else if (!finite3(&P.v[3*i])) g.what = NAN_V;
        else if (!(r > 0) || !std::isfinite(r)) g.what = NAN_R;
        else if (i < label(beta.size()) && !std::isfinite(beta[i])) g.what = NAN_BETA;
        if (g.what != NONE)
        {
            g.cell = P.cell.size() > i ? P.cell[i] : -1;
            g.value = std::isfinite(r) ? r : 0;
            worse(f, g);
            continue;
        }
        // particle CFL on the rank holding its cell
        const label c = P.cell.size() > i ? P.cell[i] : -1;
        if (c >= 0)
        {
            finding h;
            h.what = PCFL;
            h.value = mag(P.velocity(i))*dt/Foam::cbrt(V[c]);
            h.limit = maxCFL_;
            h.particle = P.id(i);
            h.cell = c;
            if (h.value > h.limit) worse(f, h);
        }
    }
}

void Foam::cfdDem::couplingGuard::overlaps(const particleCloud& P, finding& f)
{
    // bins of size >= 2 r_max: a touching pair lies in the same or a neighbouring bin
    const label n = P.n;
    double lo[3] = {GREAT, GREAT, GREAT}, hi[3] = {-GREAT, -GREAT, -GREAT}, rMax = 0;
    label nLive = 0;
    for (label i = 0; i < n; ++i)
    {
        if (!(P.r[i] > 0)) continue;
        ++nLive;
        rMax = std::max(rMax, P.r[i]);
        for (int d = 0; d < 3; ++d)
        {
            lo[d] = std::min(lo[d], P.x[3*i + d]);
            hi[d] = std::max(hi[d], P.x[3*i + d]);
        }
    }
    if (nLive < 2) return;
    // no more bins than 8 per particle: O(N) memory and time
    double h = 2*rMax;
    const double vol = (hi[0] - lo[0] + h)*(hi[1] - lo[1] + h)*(hi[2] - lo[2] + h);
    h = std::max(h, std::cbrt(vol/(8.0*nLive)));
    long nb[3];
    for (int d = 0; d < 3; ++d) nb[d] = std::max(1L, long((hi[d] - lo[d])/h) + 1);
    const long nBins = nb[0]*nb[1]*nb[2];

    // the live particles sorted by bin (a counting sort, ascending index within a bin),
    // their positions and radii copied in that order: the pair loop reads memory in order
    binOf_.assign(n, -1);
    binStart_.assign(nBins + 1, 0);
    for (label i = 0; i < n; ++i)
    {
        if (!(P.r[i] > 0)) continue;
        long b = 0;
        for (int d = 2; d >= 0; --d)
        {
            b = b*nb[d] + std::min(nb[d] - 1, long((P.x[3*i + d] - lo[d])/h));
        }
        binOf_[i] = b;
        ++binStart_[b + 1];
    }
    for (long b = 0; b < nBins; ++b) binStart_[b + 1] += binStart_[b];
    order_.assign(nLive, 0);
    sortedX_.resize(3*std::size_t(nLive));
    sortedR_.resize(nLive);
    {
        std::vector<int> fill(binStart_.begin(), binStart_.end() - 1);
        for (label i = 0; i < n; ++i)
        {
            if (binOf_[i] < 0) continue;
            const int k = fill[binOf_[i]]++;
            order_[k] = i;
            for (int d = 0; d < 3; ++d) sortedX_[3*k + d] = P.x[3*i + d];
            sortedR_[k] = P.r[i];
        }
    }

    // every pair once: a particle with the later ones of its bin and with all of the 13
    // neighbouring bins that come after its bin (the other 13 see it from their side).
    // Bins along x are consecutive in the sorted arrays, so the 13 are 5 runs of
    // particles: the next bin of the row, and the bins x-1 .. x+1 of the rows
    // (y+1, z), (y-1, z+1), (y, z+1), (y+1, z+1)
    static const int forwardRows[4][2] = { {1, 0}, {-1, 1}, {0, 1}, {1, 1} };
    finding worst;
    label worstA = -1, worstB = -1;     // the pair's indices, smaller first
    auto test = [&](int a, int b)
    {
        double d2 = 0;
        for (int d = 0; d < 3; ++d) d2 += sqr(sortedX_[3*a + d] - sortedX_[3*b + d]);
        const double sumR = sortedR_[a] + sortedR_[b];
        if (d2 >= sumR*sumR) return;
        const double frac = (sumR - std::sqrt(d2))/std::min(sortedR_[a], sortedR_[b]);
        if (frac < worst.value) return;
        const label i = std::min(order_[a], order_[b]), j = std::max(order_[a], order_[b]);
        // equal overlaps (a lattice): the pair of the smallest indices, whatever the search order
        if (frac == worst.value && (worst.what == NONE || std::make_pair(worstA, worstB) < std::make_pair(i, j))) return;
        worst.what = OVERLAP;
        worst.value = frac;
        worstA = i;
        worstB = j;
    };
    for (long c = 0; c < nb[2]; ++c)
    for (long bb = 0; bb < nb[1]; ++bb)
    for (long a = 0; a < nb[0]; ++a)
    {
        const long bin = (c*nb[1] + bb)*nb[0] + a;
        const int s0 = binStart_[bin], s1 = binStart_[bin + 1];
        if (s0 == s1) continue;
        // its own bin and the next one of its row: one run
        const int e = a + 1 < nb[0] ? binStart_[bin + 2] : s1;
        for (int k = s0; k < s1; ++k)
        {
            for (int l = k + 1; l < e; ++l) test(k, l);
        }
        const long aLo = std::max(a - 1, 0L), aHi = std::min(a + 1, nb[0] - 1);
        for (const auto& o : forwardRows)
        {
            const long b2 = bb + o[0], c2 = c + o[1];
            if (b2 < 0 || b2 >= nb[1] || c2 >= nb[2]) continue;
            const long row = (c2*nb[1] + b2)*nb[0];
            const int t0 = binStart_[row + aLo], t1 = binStart_[row + aHi + 1];
            for (int k = s0; k < s1; ++k)
            {
                for (int l = t0; l < t1; ++l) test(k, l);
            }
        }
    }
    if (worst.what != NONE)
    {
        worst.particle = P.id(worstA);
        worst.particle2 = P.id(worstB);
        worst.cell = P.cell.size() > worstA ? P.cell[worstA] : -1;
    }
    worst.limit = maxOverlap_;
    if (worst.what != NONE && worst.value > worst.limit)
    {
        worse(f, worst);
    }
}

void Foam::cfdDem::couplingGuard::cellFields
(
    const volScalarField* eps, const volScalarField* Ksl, const volVectorField* Us,
    const volVectorField& U, const volScalarField* p, finding& f
) const
{
    auto scan = [&](const scalarField& s, label what)
    {
        forAll(s, c)
        {
            if (!std::isfinite(s[c]))
            {
                finding g; g.what = what; g.cell = c; g.finite = false;
                worse(f, g);
                return;
            }
        }
    };
    auto scanV = [&](const vectorField& s, label what)
    {
        forAll(s, c)
        {
            if (!std::isfinite(s[c].x() + s[c].y() + s[c].z()))
            {
                finding g; g.what = what; g.cell = c; g.finite = false;
                worse(f, g);
                return;
            }
        }
    };
    if (eps) scan(eps->primitiveField(), NAN_EPS);
    if (Ksl) scan(Ksl->primitiveField(), NAN_KSL);
    if (Us) scanV(Us->primitiveField(), NAN_US);
    scanV(U.primitiveField(), NAN_U);
    if (p) scan(p->primitiveField(), NAN_P);
    if (!f.finite) return;

    // fluid CFL of the interstitial gas velocity, 0.5 sum_f |phi_f|/eps_f dt / V, as the
    // solver's Courant number (phi = eps_f U_f.S is the gas volume flux); from U when there
    // is no phi yet
    const scalar dt = mesh_.time().deltaTValue();
    scalarField Co;
    if (mesh_.foundObject<surfaceScalarField>("phi"))
    {
        const surfaceScalarField& phi = mesh_.lookupObject<surfaceScalarField>("phi");
        tmp<surfaceScalarField> magPhi(mag(phi));
        if (!eps && mesh_.foundObject<volScalarField>("voidfraction"))
        {
            eps = &mesh_.lookupObject<volScalarField>("voidfraction");
        }
        if (eps) magPhi = magPhi/fvc::interpolate(*eps);
        Co = 0.5*fvc::surfaceSum(magPhi)().primitiveField()/mesh_.V()*dt;
    }
    else
    {
        Co = mag(U.primitiveField())*dt/Foam::cbrt(mesh_.V().field());
    }
    finding g;
    g.what = FCFL;
    g.limit = maxCFL_;
    forAll(Co, c)
    {
        if (Co[c] > g.value) { g.value = Co[c]; g.cell = c; }
    }
    if (g.value > g.limit) worse(f, g);
}

void Foam::cfdDem::couplingGuard::countLeavers(const particleCloud& P)
{
    labelList gone;
    const label n = P.n;
    if (P.distributed)
    {
        gone = P.gone;          // found by the DEM from the atoms that changed rank
    }
    else
    {
        for (label i = 0; i < label(alive_.size()); ++i)
        {
            if (alive_[i] && !(i < n && P.r[i] > 0)) gone.append(i + 1);
        }
        alive_.assign(n, 0);
        for (label i = 0; i < n; ++i) alive_[i] = P.r[i] > 0;
    }
    if (gone.size())
    {
        nLeft_ += gone.size();
        Info<< "cfdDem: " << gone.size() << " particle(s) left the DEM domain by t = "
            << mesh_.time().timeName() << " s (removed by LIGGGHTS), ids "
            << SubList<label>(gone, min(gone.size(), label(10)))
            << (gone.size() > 10 ? " ..." : "") << "; " << nLeft_ << " left in total" << nl;
    }
}

Foam::cfdDem::couplingGuard::finding Foam::cfdDem::couplingGuard::inspect
(
    const particleCloud& P,
    const std::vector<double>& beta,
    scalar rhoParticle,
    const volScalarField& eps,
    const volScalarField& Ksl,
    const volVectorField& Us,
    const volVectorField& U
)
{
    finding f;
    countLeavers(P);
    if (!active_) return f;
    ++nChecks_;

    // particle data is the same on every rank (allreduce) or each rank's received
    // particles, with a halo of 2 r_max (manyToMany: every overlapping pair is seen by
    // the rank holding one of its centres); the cells are each rank's own
    particleValues(P, beta, f);
    if (f.finite) overlaps(P, f);
    const volScalarField* p =
        mesh_.foundObject<volScalarField>("p") ? &mesh_.lookupObject<volScalarField>("p") : nullptr;
    cellFields(&eps, &Ksl, &Us, U, p, f);
    if (f.what != NONE) f.proc = Pstream::myProcNo();

    // kinetic energy of the particles, eq.: E = sum rho_p V_p |v|^2 / 2
    if (f.finite)
    {
        scalar E = 0, Vp = 0;
        for (label i = 0; i < P.n; ++i)
        {
            if (!(P.r[i] > 0) || !P.counted(i)) continue;
            E += 0.5*rhoParticle*P.volume(i)*magSqr(P.velocity(i));
            Vp += P.volume(i);
        }
        if (P.distributed)
        {
            reduce(E, sumOp<scalar>());
            reduce(Vp, sumOp<scalar>());
        }
        const scalar Efloor = 0.5*rhoParticle*Vp*sqr(0.1);     // every particle at 0.1 m/s
        if (lastKE_ >= 0 && Vp > 0)     // no particles left: nothing to compare
        {
            finding g;
            g.what = KEJUMP;
            g.value = E/max(lastKE_, Efloor);
            g.limit = maxKEJump_;
            if (g.value > g.limit) worse(f, g);
        }
        lastKE_ = E;
    }

    return worstOverRanks(f);
}

Foam::cfdDem::couplingGuard::finding
Foam::cfdDem::couplingGuard::worstOverRanks(const finding& f)
{
    // the worst finding over the ranks (lowest rank on a tie), known to all
    if (!Pstream::parRun()) return f;
    List<scalarList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = scalarList
    ({
        scalar(f.what), f.value, f.limit, scalar(f.particle), scalar(f.particle2),
        scalar(f.cell), scalar(f.proc), scalar(f.finite)
    });
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    finding best;
    forAll(all, proci)
    {
        const scalarList& a = all[proci];
        finding g;
        g.what = label(a[0]); g.value = a[1]; g.limit = a[2];
        g.particle = label(a[3]); g.particle2 = label(a[4]);
        g.cell = label(a[5]); g.proc = label(a[6]); g.finite = a[7] > 0.5;
        worse(best, g);
    }
    return best;
}

Foam::cfdDem::couplingGuard::finding
Foam::cfdDem::couplingGuard::inspectParticles(const particleCloud& P) const
{
    // allreduce: the same on every rank (every rank holds every particle), no reduction
    // needed; manyToMany: each rank its own, the worst over the ranks
    finding f;
    auto result = [&P](const finding& g) { return P.distributed ? worstOverRanks(g) : g; };
    for (label i = 0; i < P.n; ++i)
    {
        const double r = P.r[i];
        if (r == 0) continue;                               // unused id
        if (!finite3(&P.x[3*i])) f.what = NAN_X;
        else if (!finite3(&P.v[3*i])) f.what = NAN_V;
        else if (!(r > 0) || !std::isfinite(r)) f.what = NAN_R;
        if (f.what != NONE)
        {
            f.particle = P.id(i);
            f.finite = false;
            f.proc = Pstream::myProcNo();
            return result(f);
        }
    }
    return result(f);
}

void Foam::cfdDem::couplingGuard::checkParticles
(
    long demStep,
    const particleCloud& P,
    const std::function<std::string(bool finite)>& writeState
) const
{
    stopOn(demStep, inspectParticles(P), writeState);
}

Foam::cfdDem::couplingGuard::finding
Foam::cfdDem::couplingGuard::inspectGas(const volVectorField& U) const
{
    finding f;
    if (!active_) return f;
    const volScalarField* p =
        mesh_.foundObject<volScalarField>("p") ? &mesh_.lookupObject<volScalarField>("p") : nullptr;
    cellFields(nullptr, nullptr, nullptr, U, p, f);
    if (f.what != NONE) f.proc = Pstream::myProcNo();
    return worstOverRanks(f);
}

void Foam::cfdDem::couplingGuard::checkGas
(
    long demStep,
    const volVectorField& U,
    const std::function<std::string(bool finite)>& writeState
) const
{
    stopOn(demStep, inspectGas(U), writeState);
}


void Foam::cfdDem::couplingGuard::check
(
    long demStep,
    const particleCloud& P,
    const std::vector<double>& beta,
    scalar rhoParticle,
    const volScalarField& eps,
    const volScalarField& Ksl,
    const volVectorField& Us,
    const volVectorField& U,
    const std::function<std::string(bool finite)>& writeState
)
{
    stopOn(demStep, inspect(P, beta, rhoParticle, eps, Ksl, Us, U), writeState);
}

void Foam::cfdDem::couplingGuard::stopOn
(
    long demStep,
    const finding& f,
    const std::function<std::string(bool finite)>& writeState
) const
{
    if (f.ok()) return;
    const std::string written = writeState ? writeState(f.finite) : std::string();

    OStringStream where;
    if (f.particle > 0) where << " particle " << f.particle;
    if (f.particle2 > 0) where << " and particle " << f.particle2;
    if (f.cell >= 0) where << " cell " << f.cell;
    if (f.cell >= 0 && Pstream::parRun()) where << " on processor " << f.proc;
    OStringStream amount;
    // a value just above its limit must not print as the limit: at least 12 digits, all
    // 17 when it is the limit to 1e-9
    amount.precision(int(std::max(IOstream::defaultPrecision(), 12u)));
    if (mag(f.value - f.limit) <= 1e-9*mag(f.limit)) amount.precision(17);
    if (f.finite) amount << " = " << f.value << " above the limit " << f.limit;
    // what to change for a step too long for the flow or the particles
    const char* cause =
        f.what == FCFL
      ? "    the CFD step (DEM dt x couplingInterval) is too long for the gas: a smaller "
        "couplingInterval or demTimeStep (caseParameters in a bed case)\n"
      : f.what == PCFL
      ? "    the CFD step (DEM dt x couplingInterval) is too long for the particles: a smaller "
        "couplingInterval or demTimeStep (caseParameters in a bed case)\n"
      : "";
    FatalErrorInFunction
        << "cfdDem guard: " << quantityNames[f.what] << amount.str().c_str()
        << " at DEM step " << demStep << " (t = " << mesh_.time().timeName() << " s):"
        << where.str().c_str() << nl
        << cause
        << "    limits: couplingProperties guard { maxOverlapFraction " << maxOverlap_
        << "; maxCFL " << maxCFL_ << "; maxKineticEnergyJump " << maxKEJump_ << "; }" << nl
        << "    last state: " << written.c_str() << nl
        << exit(FatalError);
}
