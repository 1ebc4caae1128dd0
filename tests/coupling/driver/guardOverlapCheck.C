/*---------------------------------------------------------------------------*\
    guardOverlapCheck: the coupling guard's overlap search against all pairs (tests only)

    The guard bins the particles (bins >= 2 r_max) and visits each pair of the same
    or neighbouring bins once. Here its largest overlap
        delta/min(r_i, r_j),  delta = r_i + r_j - |x_i - x_j|
    and the pair it names are compared with a search over all N(N-1)/2 pairs, on
    particle sets made to catch a binning error:
        random      spheres of 0.3-0.6 mm packed densely in a box (many overlaps)
        sparse      a few spheres, one overlapping pair across a bin corner
        tall        a dense box and one sphere far above it (coarser bins)
        lattice     equal overlaps everywhere: the pair of the smallest ids is named
        unused      ids with radius 0 (deleted particles) among them
        across1-26  one pair straddling the bin boundary in each of the 26 directions
    The overlap value must agree exactly (the same arithmetic), the pair by id. The
    same sets and 26 pairs overlapping by 0.31 across the bin boundaries again at the
    default limit 0.3: reported exactly when the largest overlap exceeds it.
    Prints one line per set and exits 1 on any difference.
\*---------------------------------------------------------------------------*/
#include "fvCFD.H"
#include "couplingGuard.H"
#include <random>

using namespace Foam::cfdDem;

namespace
{
    struct brute { double value = 0; label a = -1, b = -1; };

    brute allPairs(const particleCloud& P)
    {
        brute w;
        for (label i = 0; i < P.n; ++i)
        {
            if (!(P.r[i] > 0)) continue;
            for (label j = i + 1; j < P.n; ++j)
            {
                if (!(P.r[j] > 0)) continue;
                double d2 = 0;
                for (int d = 0; d < 3; ++d) d2 += sqr(P.x[3*i + d] - P.x[3*j + d]);
                const double sumR = P.r[i] + P.r[j];
                if (d2 >= sumR*sumR) continue;
                const double frac = (sumR - std::sqrt(d2))/std::min(P.r[i], P.r[j]);
                if (frac > w.value) { w.value = frac; w.a = i + 1; w.b = j + 1; }
            }
        }
        return w;
    }

    void add(particleCloud& P, double x, double y, double z, double r)
    {
        P.x.insert(P.x.end(), {x, y, z});
        P.v.insert(P.v.end(), {0.0, 0.0, 0.0});
        P.r.push_back(r);
        ++P.n;
    }
}

int main(int argc, char *argv[])
{
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    volScalarField eps
    (
        IOobject("voidfraction", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh, dimensionedScalar("one", dimless, 1.0)
    );
    volScalarField Ksl
    (
        IOobject("Ksl", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh, dimensionedScalar("zero", dimDensity/dimTime, 0.0)
    );
    volVectorField Us
    (
        IOobject("Us", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh, dimensionedVector("zero", dimVelocity, Zero)
    );
    volVectorField U
    (
        IOobject("U", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
        mesh, dimensionedVector("zero", dimVelocity, Zero)
    );
    // every overlap reported (the limit tiny), nothing else
    dictionary dict;
    dictionary g;
    g.add("maxOverlapFraction", 1e-300);
    g.add("maxCFL", 1e300);
    g.add("maxKineticEnergyJump", 1e300);
    dict.add("guard", g);

    std::mt19937_64 rng(20261218);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::vector<std::pair<std::string, particleCloud>> sets;
    {
        particleCloud P;                    // dense random, radii 0.3-0.6 mm
        for (int k = 0; k < 4000; ++k)
            add(P, 0.02*u01(rng), 0.01*u01(rng), 0.02*u01(rng), 3e-4 + 3e-4*u01(rng));
        sets.emplace_back("random", P);
    }
    {
        particleCloud P;                    // sparse: one pair overlapping across a bin corner
        for (int k = 0; k < 40; ++k)
            add(P, 0.05*u01(rng), 0.05*u01(rng), 0.05*u01(rng), 1e-4);
        add(P, 0.0101, 0.0101, 0.0101, 5e-4);
        add(P, 0.0101 + 5.5e-4, 0.0101 + 5.5e-4, 0.0101 + 5.5e-4, 5e-4);
        sets.emplace_back("sparse", P);
    }
    {
        particleCloud P;                    // tall: a dense box and one sphere 0.8 m above
        for (int k = 0; k < 3000; ++k)
            add(P, 0.01*u01(rng), 0.004*u01(rng), 0.01*u01(rng), 5e-4);
        add(P, 0.005, 0.002, 0.8, 5e-4);
        sets.emplace_back("tall", P);
    }
    {
        particleCloud P;                    // lattice: all neighbours overlap equally
        for (int i = 0; i < 12; ++i)
        for (int j = 0; j < 5; ++j)
        for (int k = 0; k < 12; ++k)
            add(P, 8e-4*i, 8e-4*j, 8e-4*k, 5e-4);
        sets.emplace_back("lattice", P);
    }
    {
        particleCloud P;                    // unused ids (radius 0) among the particles
        for (int k = 0; k < 3000; ++k)
            add(P, 0.02*u01(rng), 0.01*u01(rng), 0.02*u01(rng), k % 7 == 3 ? 0.0 : 4e-4 + 2e-4*u01(rng));
        P.x[3*10] = P.x[3*11] + 1e-5;       // a deleted particle almost on top of a live one
        P.x[3*10 + 1] = P.x[3*11 + 1];
        P.x[3*10 + 2] = P.x[3*11 + 2];
        P.r[10] = 0.0;
        sets.emplace_back("unused", P);
    }

    // one overlapping pair across the bin boundary in each of the 26 directions: a tiny
    // sphere at the origin fixes bins of 1 mm (2 r_max), the pair of radius 0.5 mm
    // straddles (1, 1, 1) mm, its centres half a distance a apart along the direction
    auto across = [&](const std::string& prefix, double halfDistance)
    {
        const label first = sets.size();
        for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
        {
            if (!dx && !dy && !dz) continue;
            particleCloud P;
            add(P, 0, 0, 0, 1e-5);
            const double a = halfDistance/std::sqrt(double(dx*dx + dy*dy + dz*dz));
            add(P, 1e-3 - a*dx, 1e-3 - a*dy, 1e-3 - a*dz, 5e-4);
            add(P, 1e-3 + a*dx, 1e-3 + a*dy, 1e-3 + a*dz, 5e-4);
            sets.emplace_back(prefix + std::to_string(sets.size() - first + 1), P);
        }
    };
    across("across", 4.5e-4);                   // overlapping by 0.2 of the radius
    const label nDefault = sets.size();
    // the same with the pair overlapping by 0.31 of its radius, for the default limit
    // 0.3: just above it (the pairs above, 0.2, are below it)
    across("limit0.3-across", 0.5*(2 - 0.31)*5e-4);

    // at the limit 1e-300 every overlap is reported; at 0.3 (the default) the largest only
    // if it exceeds 0.3, and then with the same value and pair as the search over all pairs
    dictionary atDefault(dict);
    atDefault.subDict("guard").set("maxOverlapFraction", 0.3);
    label nFailed = 0, nChecked = 0, nBelow = 0;
    auto check = [&](const std::string& name, particleCloud& P, const dictionary& d, double limit)
    {
        P.cell.setSize(P.n, -1);
        const std::vector<double> beta(P.n, 0.0);
        couplingGuard guard(d, mesh);
        const couplingGuard::finding f = guard.inspect(P, beta, 2500, eps, Ksl, Us, U);
        const brute b = allPairs(P);
        const bool overlap = std::string(couplingGuard::quantityNames[f.what]) == "overlap / smaller radius";
        const bool expected = b.value > limit;
        const bool same = expected
            ? overlap && f.value == b.value && f.particle == b.a && f.particle2 == b.b
            : f.ok();
        Info<< "guardOverlapCheck " << name << " (limit " << limit << "): " << P.n << " particles, guard "
            << couplingGuard::quantityNames[f.what] << " " << f.value << " ids " << f.particle << ' '
            << f.particle2 << ", all pairs " << b.value << " ids " << b.a << ' ' << b.b
            << (same ? ": same" : ": DIFFERENT") << endl;
        if (!same || !(b.value > 0)) ++nFailed;
        if (!expected) ++nBelow;
        ++nChecked;
    };
    for (label k = 0; k < nDefault; ++k) check(sets[k].first, sets[k].second, dict, 1e-300);
    for (auto& s : sets) check(s.first, s.second, atDefault, 0.3);
    Info<< "guardOverlapCheck: " << nFailed << " of " << nChecked << " checks differ (" << nBelow
        << " with the largest overlap below the limit)" << endl;
    return nFailed ? 1 : 0;
}
