/* ----------------------------------------------------------------------
    Mikami et al. (1998) capillary liquid-bridge regression, as printed in
    the seed paper, eqs. (14)-(22).  Pure C++, no LIGGGHTS dependency, so the
    formula can be unit-tested on its own (tests/plugin/mikami_formula_test).

        f^   = exp(A h^ + B) + C                                       (14)
        h^_c = (c_theta theta + c_0) V^^e                              (15),(19)
        A    = a V^^alpha                                              (16),(20)
        B    = (b_1 ln V^ + b_2) theta^2 + b_3 ln V^ + b_4             (17),(21)
        C    = c_1 ln V^ + c_2                                         (18),(22)

    with h^ = h/R (or h/(2R), the half gap: scaledGap), f^ = f/(pi R gamma) and
        V^ = V/(pi R^3)   (seed scaling, as printed; the default)
        V^ = V/R^3        (Mikami's original scaling).
    theta is the contact angle in radians; h the surface-to-surface gap.
    Eq. (14) as printed reads exp(A h^_c + B) + C; the gap h^ is meant (with
    h^_c the expression would not depend on the distance at all).
---------------------------------------------------------------------- */

#ifndef CFDDEM_MIKAMI_BRIDGE_H
#define CFDDEM_MIKAMI_BRIDGE_H

#include <cmath>

namespace Mikami
{

// Regression coefficients of one geometry (particle-particle or particle-wall)
struct Coefficients
{
    double hc_theta, hc_0, hc_exp;          // rupture distance  (15) / (19)
    double A_pre, A_exp;                    // A                 (16) / (20)
    double B_theta_ln, B_theta_0, B_ln, B_0;// B                 (17) / (21)
    double C_ln, C_0;                       // C                 (18) / (22)
};

// eqs. (15)-(18)
static const Coefficients particleParticle =
    { 0.62, 0.99, 0.34,   -1.1, -0.53,   -0.34, -0.96, -0.019, 0.48,   0.0042, 0.078 };

// eqs. (19)-(22)
static const Coefficients particleWall =
    { 0.22, 0.95, 0.32,   -1.9, -0.51,   -0.016, -0.76, -0.12, 1.2,    0.013, 0.18 };

// eqs. (19)-(22) with -0.012 ln V^ instead of -0.12 ln V^ in eq. (21): the
// decimal-slip reading (`mikami_wall bounded`).  Its force at contact stays
// below the sphere-plate limit 4 pi R gamma cos(theta) (about 0.92 of it at
// V^ = 1e-3, theta = 0), as the pair regression does with its limit 2 pi R gamma.
static const Coefficients particleWallBounded =
    { 0.22, 0.95, 0.32,   -1.9, -0.51,   -0.016, -0.76, -0.012, 1.2,   0.013, 0.18 };

enum VolumeScaling { SEED = 0, ORIGINAL = 1 };

// Dimensionless gap: h^ = h/R (FULL, the surface-to-surface gap, the default)
// or h^ = h/(2R) (HALF, the half gap), in eq. (14) and in the rupture test.
enum GapConvention { FULL_GAP = 0, HALF_GAP = 1 };

// h^ from the surface-to-surface gap h and the (effective) radius R
inline double scaledGap(double h, double R, GapConvention gap)
{
    const double hh = h/R;
    return gap == HALF_GAP ? 0.5*hh : hh;     // 0.5*(h/R) == h/(2R) exactly
}

// the rupture distance in metres of a bridge with h^_c, radius R
inline double ruptureGap(double hc, double R, GapConvention gap)
{
    return gap == HALF_GAP ? 2.0*hc*R : hc*R;
}

// V^ from the bridge volume V and the (effective) radius R
inline double scaledVolume(double V, double R, VolumeScaling scaling)
{
    const double R3 = R*R*R;
    return scaling == SEED ? V/(M_PI*R3) : V/R3;
}

// The dimensionless bridge of one V^ and theta: f^(h^) = exp(A h^ + B) + C
struct Bridge
{
    double A, B, C;
    double hc;              // rupture distance h^_c

    // f^ at the dimensionless gap h^; overlapping surfaces (h^ < 0) get f^(0)
    double force(double h) const
    {
        if (h < 0.0) h = 0.0;
        return std::exp(A*h + B) + C;                                 // (14)
    }

    // integral of f^ dh^ from 0 to h^_c: the rupture energy / (pi gamma R^2)
    double ruptureEnergy() const
    {
        return std::exp(B)*(std::exp(A*hc) - 1.0)/A + C*hc;
    }
};

inline Bridge bridge(const Coefficients& k, double Vhat, double theta)
{
    const double lnV = std::log(Vhat);
    const double t2 = theta*theta;
    Bridge b;
    b.hc = (k.hc_theta*theta + k.hc_0)*std::pow(Vhat, k.hc_exp);     // (15) (19)
    b.A  = k.A_pre*std::pow(Vhat, k.A_exp);                           // (16) (20)
    b.B  = (k.B_theta_ln*lnV + k.B_theta_0)*t2 + k.B_ln*lnV + k.B_0;  // (17) (21)
    b.C  = k.C_ln*lnV + k.C_0;                                        // (18) (22)
    return b;
}

// Effective radius of an unequal pair: the harmonic mean 2 R_i R_j/(R_i + R_j)
// (Derjaguin's radius; reduces to R for equal spheres).  Walls use R_i.
inline double effectiveRadius(double Ri, double Rj)
{
    return 2.0*Ri*Rj/(Ri + Rj);
}

// Bridge volume of a pair: (phi_i V_i + phi_j V_j)/2 with V = 4/3 pi R^3
inline double pairVolume(double phi_i, double Ri, double phi_j, double Rj)
{
    return (2.0/3.0)*M_PI*(phi_i*Ri*Ri*Ri + phi_j*Rj*Rj*Rj);
}

// Bridge volume particle-wall: phi_i V_i
inline double wallVolume(double phi_i, double Ri)
{
    return (4.0/3.0)*M_PI*phi_i*Ri*Ri*Ri;
}

// Bridge volumes from the liquid weight fraction w = liquid mass / particle
// mass and the liquid density rho_l: pair (m_i w_i + m_j w_j)/(2 rho_l) (equal
// spheres: m w/rho_l, like pairVolume), wall m_i w_i/rho_l
inline double pairVolumeFromWeight(double m_i, double w_i, double m_j, double w_j, double rho_l)
{
    return (m_i*w_i + m_j*w_j)/(2.0*rho_l);
}

inline double wallVolumeFromWeight(double m_i, double w_i, double rho_l)
{
    return m_i*w_i/rho_l;
}

} // namespace Mikami

#endif
