/* ----------------------------------------------------------------------
    cohesion mikami: the capillary liquid bridge of the seed paper,
    eqs. (14)-(22) (Mikami et al. 1998), for particle-particle contacts and
    for walls (primitive and mesh), as a LIGGGHTS 3.8 cohesion model.

    Properties (fix property/global):
        surfaceTension  scalar       gamma [N/m]
        contactAngle    peratomtype  theta [degrees]; a pair uses the mean
        liquidContent   peratomtype  phi = liquid volume / particle volume
      or
        liquidWeightFraction peratomtype  w = liquid mass / particle mass
        liquidDensity   scalar       rho_l [kg/m3]
    Bridge volume: (phi_i V_i + phi_j V_j)/2 particle-particle, phi_i V_i
    particle-wall; with w: (m_i w_i + m_j w_j)/(2 rho_l), m_i w_i/rho_l.
    Effective radius: 2 R_i R_j/(R_i + R_j) (R_i at a wall).

    Keywords (pair_style gran ... / fix wall/gran ...):
        mikami_volume_scaling seed|original   V^ = V/(pi R^3) | V/R^3
        mikami_hysteresis     on|off          bridge forms at contact and
                                              lives until h > h_c | force
                                              whenever h < h_c
        mikami_overlap        hold|none|ramp  force f(0) | zero while the
                                              surfaces overlap | f(0) falling
                                              linearly to zero at the overlap
                                              depth D (continuous at contact)
        mikami_overlap_depth  D               [m] the ramp's depth (ramp only)
        mikami_gap            full|half       h^ = h/R | h/(2R)
        mikami_wall           seed|bounded    eq. (21) with -0.12 ln V^ |
                                              -0.012 ln V^ (walls)
        mikami_partners       on|off          per-atom bridge partners
                                              (bridgePartners, wallBridges;
                                              pair style only)
        mikami_partners_every N               record them only on steps that
                                              are multiples of N (default 1;
                                              the fixes' peratom_freq, so a
                                              dump or variable that reads them
                                              on other steps is refused)
    The count of live bridges is kept per atom in fix property/atom
    liquidBridges (f_liquidBridges[1] particle-particle, [2] particle-wall);
    with mikami_partners on the partners' ids in bridgePartners (16 columns,
    pair style) and a 0/1 flag per wet wall in wallBridges (walls).
---------------------------------------------------------------------- */

#ifdef COHESION_MODEL
COHESION_MODEL(COHESION_MIKAMI,mikami,23)
#else

#ifndef COHESION_MODEL_MIKAMI_H_
#define COHESION_MODEL_MIKAMI_H_

#include "contact_models.h"
#include "cohesion_model_base.h"
#include "global_properties.h"
#include "fix_property_atom.h"
#include "modify.h"
#include "neighbor.h"
#include "comm.h"
#include "atom.h"
#include "force.h"
#include "update.h"
#include "mikami_bridge.h"

#include <string>
#include <vector>
#include <sstream>

namespace LIGGGHTS {
namespace ContactModels {

// Free cohesion-model id (used ids: 1, 2, 7, 8 in LIGGGHTS 3.8; forks use 3,
// 4, 6, 9, 11, 15).  Registered by register_mikami.cpp.
static const int COHESION_MIKAMI = 23;

template<>
class CohesionModel<COHESION_MIKAMI> : public CohesionModelBase
{
public:
    CohesionModel(LAMMPS *lmp, IContactHistorySetup *hsetup, class ContactModelBase *cmb);

    void registerSettings(Settings &settings);
    void postSettings(IContactHistorySetup *, ContactModelBase *);
    void connectToProperties(PropertyRegistry &registry);

    void beginPass(SurfacesIntersectData &, ForceData &, ForceData &);
    void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
    void endSurfacesIntersect(SurfacesIntersectData &, ForceData &, ForceData &) {}

    // touching or overlapping surfaces: the h = 0 force, the bridge forms
    __attribute__((always_inline)) inline void surfacesIntersect(SurfacesIntersectData &sidata, ForceData &i_forces, ForceData &j_forces)
    {
        double R;
        const Bridge *b = bridgeOf(sidata, R);
        if (!b) return;                                     // no liquid on this pair

        if (sidata.computeflag && sidata.shearupdate) sidata.contact_history[history_offset_] = 1.0;
        if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_COHESION_MODEL;
        count(sidata);

        const double f0 = piGamma_*R*(b->expB + b->C);      // (14), h = 0
        if (overlap_ == OVERLAP_HOLD)                       // mikami_overlap none: the bridge lives, no force
            applyForce(sidata, f0, sidata.en, i_forces, j_forces);
        else if (overlap_ == OVERLAP_RAMP && sidata.deltan < overlapDepth_)
            applyForce(sidata, f0*(1.0 - sidata.deltan/overlapDepth_), sidata.en, i_forces, j_forces);
    }

    // separated surfaces within the neighbour range: the bridge lives or breaks
    __attribute__((always_inline)) inline void surfacesClose(SurfacesCloseData &scdata, ForceData &i_forces, ForceData &j_forces)
    {
        double &state = scdata.contact_history[history_offset_];
        if (hysteresis_ && state == 0.0) return;            // never touched, or ruptured (flag cleared then)
        double R;
        const Bridge *b = bridgeOf(scdata, R);
        if (!b) return;

        const bool update = scdata.computeflag && scdata.shearupdate;
        const double r = std::sqrt(scdata.rsq);
        double h = (r - scdata.radsum)/R;                   // h^: surface-to-surface gap / R
        if (gap_ == Mikami::HALF_GAP) h *= 0.5;             // h^ = h/(2R): same bits as the division
        if (h >= b->hc)                                     // rupture
        {
            if (update) state = 0.0;
            if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_COHESION_MODEL;
            return;
        }
        if (update) state = 1.0;
        if (scdata.contact_flags) *scdata.contact_flags |= CONTACT_COHESION_MODEL;
        count(scdata);

        const double rinv = 1.0/r;
        const double en[3] = { scdata.delta[0]*rinv, scdata.delta[1]*rinv, scdata.delta[2]*rinv };
        applyForce(scdata, piGamma_*R*(b->expB*std::exp(b->A*h) + b->C), en, i_forces, j_forces); // (14)
        scdata.has_force_update = true;
    }

private:
    // dimensionless bridge of a type pair with exp(B) kept
    struct Bridge : Mikami::Bridge { double expB; bool wet; };

    // the bridge of this contact and its radius R (pp: 2RiRj/(Ri+Rj), pw: Ri).
    // Equal radii (and walls) use the per-type table: V^ then depends on the
    // types only.  Unequal radii are evaluated per contact (slower).
    inline const Bridge *bridgeOf(const SurfacesCloseData &d, double &R)
    {
        if (weightFraction_) return weightBridgeOf(d, R);
        const Bridge *b;
        if (d.is_wall) { R = d.radi; b = &wallTable_[d.itype*ntypes1_ + d.jtype]; }
        else if (d.radi == d.radj) { R = d.radi; b = &pairTable_[d.itype*ntypes1_ + d.jtype]; }
        else
        {
            R = Mikami::effectiveRadius(d.radi, d.radj);
            unequal_ = pairBridge(d.itype, d.radi, d.jtype, d.radj);
            b = &unequal_;
        }
        if (!b->wet) return 0;
        return b;
    }

    // liquidWeightFraction: V from the atoms' masses, evaluated per contact;
    // the last bridge is kept, so a bed of one V^ evaluates (15)-(22) once
    inline const Bridge *weightBridgeOf(const SurfacesCloseData &d, double &R)
    {
        const double *m = atom->rmass;
        double V;
        if (d.is_wall)
        {
            R = d.radi;
            V = Mikami::wallVolumeFromWeight(m[d.i], weight_[d.itype], liquidDensity_);
        }
        else
        {
            R = d.radi == d.radj ? d.radi : Mikami::effectiveRadius(d.radi, d.radj);
            V = Mikami::pairVolumeFromWeight(m[d.i], weight_[d.itype], m[d.j], weight_[d.jtype], liquidDensity_);
        }
        if (!(V > 0.0)) return 0;
        const double Vhat = Mikami::scaledVolume(V, R, Mikami::VolumeScaling(scaling_));
        const double theta = 0.5*(contactAngle_[d.itype] + contactAngle_[d.jtype]);
        if (Vhat != lastVhat_ || theta != lastTheta_) newWeightBridge(d, R, Vhat, theta);
        return &last_;
    }
    void newWeightBridge(const SurfacesCloseData &d, double R, double Vhat, double theta);

    Bridge pairBridge(int itype, double Ri, int jtype, double Rj) const;
    Bridge wallBridge(int itype, int wtype) const;
    Bridge makeBridge(double Vhat, double theta) const;
    double contactDistanceFactor(PropertyRegistry &registry, bool walls) const;
    FixPropertyAtom *liquidBridges();
    FixPropertyAtom *perAtomFix(const char *name, int columns, bool create);
    int wallIndex() const;
    void connectLiquid(PropertyRegistry &registry);

    // attractive force of magnitude F on i (along -en) and its reaction on j
    inline void applyForce(const SurfacesCloseData &d, double F, const double *en,
                           ForceData &i_forces, ForceData &j_forces) const
    {
        const double fx = -F*en[0], fy = -F*en[1], fz = -F*en[2];
        i_forces.delta_F[0] += fx;
        i_forces.delta_F[1] += fy;
        i_forces.delta_F[2] += fz;
        if (!d.is_wall)
        {
            j_forces.delta_F[0] -= fx;
            j_forces.delta_F[1] -= fy;
            j_forces.delta_F[2] -= fz;
        }
    }

    // live-bridge count per atom (newton off: each rank counts its own atoms)
    inline void count(const SurfacesCloseData &d) const
    {
        if (d.is_wall)
        {
            if (bridges_ && d.computeflag) bridges_->array_atom[d.i][1] += 1.0;
            if (wallFlags_ && d.computeflag && update->ntimestep % wallFlags_->peratom_freq == 0)
                wallFlags_->array_atom[d.i][wallColumn_] = 1.0;
            return;
        }
        if (!count_ || !d.computeflag) return;
        count_[2*d.i] += 1.0;                               // rows of 2, one block
        if (partners_) addPartner(d.i, d.j);
        if (d.j < nlocal_)
        {
            count_[2*d.j] += 1.0;
            if (partners_) addPartner(d.j, d.i);
        }
    }

    // the tag of j into the next free slot of local atom i (its count, just raised, - 1)
    inline void addPartner(int i, int j) const
    {
        const int slot = int(count_[2*i]) - 1;
        if (slot < PARTNER_SLOTS) partners_[PARTNER_SLOTS*i + slot] = double(atom->tag[j]);
    }

public:
    static const int PARTNER_SLOTS = 16;        // columns of bridgePartners
    static const int WALL_COLUMNS = 8;          // columns of wallBridges (wet walls at most)
    enum { OVERLAP_HOLD = 0, OVERLAP_NONE = 1, OVERLAP_RAMP = 2 };
    enum { WALL_SEED = 0, WALL_BOUNDED = 1 };

private:

    bool is_wall_;
    int history_offset_;          // "mikami_bridge": 1 while the bridge lives
    int scaling_;                 // Mikami::VolumeScaling
    bool hysteresis_;
    int overlap_;                 // OVERLAP_HOLD | OVERLAP_NONE | OVERLAP_RAMP
    double overlapDepth_;         // [m] mikami_overlap ramp: the overlap at which the force is zero
    int gap_;                     // Mikami::GapConvention
    int wallForm_;                // WALL_SEED | WALL_BOUNDED
    bool wantPartners_;           // mikami_partners on
    double partnersEvery_;        // mikami_partners_every: steps between recordings of the partners
    IContactHistorySetup *hsetup_;// the pair style or the fix wall/gran
    double surfaceTension_;
    double piGamma_;              // pi gamma
    double *contactAngle_;        // [rad], per type
    double *liquidContent_;       // per type (liquidWeightFraction: w rho_max/rho_l, for the neighbour range)
    bool weightFraction_;         // liquidWeightFraction + liquidDensity instead of liquidContent
    double *weight_;              // w per type
    double liquidDensity_;        // rho_l
    std::vector<double> phiBound_;// w rho_max/rho_l per type
    double maxDensity_;           // rho_max of the particles, for the neighbour range
    double reach_;                // registered neighbour factor - 1
    Bridge last_;                 // the last per-contact bridge (weight fraction)
    double lastVhat_, lastTheta_;
    int ntypes1_;                 // number of atom types + 1
    std::vector<Bridge> pairTable_, wallTable_;   // [itype*ntypes1_ + jtype]
    Bridge unequal_;
    FixPropertyAtom *bridges_;    // liquidBridges
    double *count_;               // its per-atom array (pp, pw) during a pair pass (0: not counting)
    int nlocal_;
    FixPropertyAtom *partnerFix_; // bridgePartners (pair style, mikami_partners on)
    double *partners_;            // its per-atom array during a pair pass (0: not recording)
    FixPropertyAtom *wallFlags_;  // wallBridges: walls set their column, the pair style resets it
    int wallColumn_;              // this wall's column in wallBridges
};

} // namespace ContactModels
} // namespace LIGGGHTS

#endif // COHESION_MODEL_MIKAMI_H_
#endif
