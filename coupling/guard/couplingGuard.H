/*---------------------------------------------------------------------------*\
    cfdDem: couplingGuard

    Checked every coupling interval, on what the coupling already holds (every
    particle on every rank, the exchanged cell fields), for what precedes a
    blow-up:

      - NaN/Inf in particle x, v, r, the drag coefficients beta, and in the
        exchanged fields eps, Ksl, Us and the gas U, p
      - overlap of two particles above maxOverlapFraction of the smaller radius,
            delta = r_i + r_j - |x_i - x_j| > f_max min(r_i, r_j)
        (all pairs, binned on a grid of cells >= 2 r_max: O(N))
      - particle CFL  |v| dt_CFD / cbrt(V_cell)  > maxCFL
      - fluid CFL     0.5 sum_f |phi_f|/eps_f dt / V > maxCFL (the solver's Courant
        number of the interstitial gas velocity; phi = eps_f U_f.S)
      - particles that left the DEM domain (LIGGGHTS deletes them; an id that
        disappears) are counted and reported by id, whether active or not
      - particle kinetic energy E = sum m_p |v|^2/2 (m_p = rho_p V_p, rho_p the
        smallest density of the DEM) growing by more than maxKineticEnergyJump
        from one interval to the next (from at least the energy of all particles
        at 0.1 m/s, so a bed starting from rest does not trip it)

    The particle values (NaN/Inf x, v, r) are also checked as soon as LIGGGHTS
    hands them over, before they are located or enter the drag (checkParticles),
    and the gas (NaN/Inf U, p; fluid CFL) before the particle forces (checkGas).
    The NaN/Inf checks of particle data run even with active false: no NaN may
    travel silently.

    On a violation the run stops (FatalError, non-zero exit) with the step,
    the particle id(s) or cell, the quantity, its value and the limit, after
    writeState(finite) wrote what is left to inspect.

    couplingProperties:
        guard
        {
            active               true;   // default
            maxOverlapFraction   0.3;
            maxCFL               1;
            maxKineticEnergyJump 1e3;
        }
\*---------------------------------------------------------------------------*/
#ifndef cfdDem_couplingGuard_H
#define cfdDem_couplingGuard_H

#include "fvMesh.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "particleCloud.H"
#include <functional>
#include <string>
#include <vector>

namespace Foam
{
namespace cfdDem
{

class couplingGuard
{
public:
    //- What it found, worst first; empty quantity = all well
    struct finding
    {
        label what = 0;         // index into quantityNames, 0 = all well
        scalar value = 0, limit = 0;
        label particle = -1, particle2 = -1;   // LIGGGHTS ids (1-based), -1 none
        label cell = -1, proc = -1;            // cell on processor proc, -1 none
        bool finite = true;                    // false: NaN/Inf found
        bool ok() const { return what == 0; }
        //- value/limit, infinite for NaN/Inf: the worst finding wins
        scalar severity() const;
    };
    static const char* const quantityNames[];

private:
    const fvMesh& mesh_;
    bool active_;
    scalar maxOverlap_, maxCFL_, maxKEJump_;
    scalar lastKE_ = -1;
    label nChecks_ = 0;
    std::vector<char> alive_;              // ids present at the last check
    label nLeft_ = 0;                      // particles that left the DEM domain so far

    void countLeavers(const particleCloud& P);

    // binning buffers (kept between calls)
    std::vector<int> binStart_, order_;
    std::vector<double> sortedX_, sortedR_;   // positions and radii in bin order
    std::vector<long> binOf_;

    void particleValues(const particleCloud& P, const std::vector<double>& beta, finding& f) const;
    void overlaps(const particleCloud& P, finding& f);
    void cellFields
    (
        const volScalarField* eps, const volScalarField* Ksl, const volVectorField* Us,
        const volVectorField& U, const volScalarField* p, finding& f
    ) const;
    //- the worst finding over the ranks, known to all
    static finding worstOverRanks(const finding& f);
    //- on a finding: writeState(finite), then FatalError with the DEM step,
    //  particle/cell, quantity, value, limit and what was written
    void stopOn
    (
        long demStep,
        const finding& f,
        const std::function<std::string(bool finite)>& writeState
    ) const;

public:
    couplingGuard(const dictionary& couplingDict, const fvMesh& mesh);

    bool active() const { return active_; }
    scalar maxOverlapFraction() const { return maxOverlap_; }
    scalar maxCFL() const { return maxCFL_; }
    scalar maxKineticEnergyJump() const { return maxKEJump_; }
    //- Particles that left the DEM domain (deleted by LIGGGHTS) since the start
    label nLeft() const { return nLeft_; }

    //- All checks; nothing written, nothing stopped
    finding inspect
    (
        const particleCloud& P,
        const std::vector<double>& beta,
        scalar rhoParticle,
        const volScalarField& eps,
        const volScalarField& Ksl,
        const volVectorField& Us,
        const volVectorField& U
    );

    //- NaN/Inf in particle x, v, r as LIGGGHTS handed them over, before they are
    //  located or enter the drag (always on, also with active false)
    finding inspectParticles(const particleCloud& P) const;
    void checkParticles
    (
        long demStep,
        const particleCloud& P,
        const std::function<std::string(bool finite)>& writeState
    ) const;

    //- The gas alone (NaN/Inf in U, p; fluid CFL), before it is used for the
    //  particle forces: a corrupt gas state stops here, not in a floating-point trap
    finding inspectGas(const volVectorField& U) const;
    void checkGas
    (
        long demStep,
        const volVectorField& U,
        const std::function<std::string(bool finite)>& writeState
    ) const;

    //- inspect(); on a finding: writeState(finite), then FatalError with
    //  the DEM step, particle/cell, quantity, value and limit
    void check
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
    );
};

} // namespace cfdDem
} // namespace Foam

#endif
