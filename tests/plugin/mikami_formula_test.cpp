// Unit test of src/mikami_bridge.h (eqs. 14-22) against values computed by hand
// from the paper's equations, evaluated by hand (4 digits), and the
// independent evaluation tests/plugin/mikami_reference.py (6 digits).
#include "mikami_bridge.h"

#include <cmath>
#include <cstdio>

static int failures = 0;

static void check(const char *what, double value, double reference, double rtol)
{
    const double err = std::fabs(value - reference)/std::fabs(reference);
    const bool ok = err <= rtol && std::isfinite(value);
    std::printf("%-58s %.6g  reference %.6g  rel.err %.1e  %s\n", what, value, reference, err, ok ? "ok" : "FAIL");
    if (!ok) ++failures;
}

int main()
{
    using namespace Mikami;
    const double R = 0.5e-3, gamma = 0.073;
    const double Vp = 4.0/3.0*M_PI*R*R*R;

    // seed scaling V^ = V/(pi R^3), particle-particle (eqs. (14)-(18) by hand)
    for (int k = 0; k < 2; ++k)
    {
        const double phi = k == 0 ? 1e-3 : 1e-2;
        const double f0[] = { 1.8829, 1.8141 }, hc[] = { 0.1043, 0.2281 }, E[] = { 3.10e-9, 9.28e-9 };
        const Bridge b = bridge(particleParticle, scaledVolume(phi*Vp, R, SEED), 0.0);
        char s[100];
        std::snprintf(s, sizeof(s), "pp seed V=%g Vp: f^(0)", phi);              check(s, b.force(0.0), f0[k], 5e-4);
        std::snprintf(s, sizeof(s), "pp seed V=%g Vp: h^_c", phi);               check(s, b.hc, hc[k], 5e-4);
        std::snprintf(s, sizeof(s), "pp seed V=%g Vp: rupture energy [J]", phi);
        check(s, b.ruptureEnergy()*M_PI*gamma*R*R, E[k], 5e-3);
        std::snprintf(s, sizeof(s), "pp seed V=%g Vp: overlap gives f^(0)", phi);
        check(s, b.force(-0.01), f0[k], 5e-4);
    }
    // seed scaling at a gap (mikami_reference.py)
    check("pp seed V^=1.333e-3 f^(0.05)", bridge(particleParticle, 4.0/3.0*1e-3, 0.0).force(0.05), 0.342088, 1e-5);
    check("pp seed V^=1.333e-2 f^(0.10)", bridge(particleParticle, 4.0/3.0*1e-2, 0.0).force(0.10), 0.653002, 1e-5);

    // original scaling V^ = V/R^3 (Mikami et al. 1998, F/(pi R gamma), by hand)
    const double VR3[] = { 1e-3, 1e-3, 1e-3, 1e-2, 1e-2, 1e-2 };
    const double DR[]  = { 0.0, 0.01, 0.05, 0.0, 0.05, 0.10 };
    const double F[]   = { 1.8917, 1.2502, 0.2658, 1.8225, 0.9967, 0.5575 };
    for (int k = 0; k < 6; ++k)
    {
        const double V = VR3[k]*R*R*R;
        const Bridge b = bridge(particleParticle, scaledVolume(V, R, ORIGINAL), 0.0);
        char s[100];
        std::snprintf(s, sizeof(s), "pp original V/R^3=%g D/R=%g: F/(pi R gamma)", VR3[k], DR[k]);
        check(s, b.force(DR[k]), F[k], 5e-4);
    }
    check("pp original V/R^3=1e-3: h^_c", bridge(particleParticle, 1e-3, 0.0).hc, 0.0945443, 1e-5);
    check("pp original V/R^3=1e-2: h^_c", bridge(particleParticle, 1e-2, 0.0).hc, 0.20684, 1e-5);

    // particle-wall, eqs. (19)-(22) (mikami_reference.py; the same values evaluated by hand
    // from the printed equations agree to 6 digits)
    const double pwV[] = { 1e-3, 1e-3, 1e-3, 1e-2, 1e-2 };
    const double pwH[] = { 0.0, 0.02, 0.08, 0.0, 0.1 };
    const double pwF[] = { 7.69615, 2.18891, 0.13429, 5.88983, 0.909184 };
    for (int k = 0; k < 5; ++k)
    {
        char s[100];
        std::snprintf(s, sizeof(s), "pw V^=%g h^=%g: f^", pwV[k], pwH[k]);
        check(s, bridge(particleWall, pwV[k], 0.0).force(pwH[k]), pwF[k], 1e-5);
    }
    check("pw V^=1e-3: h^_c", bridge(particleWall, 1e-3, 0.0).hc, 0.104165, 1e-5);
    check("pw V^=1e-2: h^_c", bridge(particleWall, 1e-2, 0.0).hc, 0.217632, 1e-5);
    // eq. (21) as printed: pw contact force ~3.9 x 2 pi R gamma at V^ = 1e-3 (vs 2 for a sphere-plate)
    check("pw V^=1e-3: f^(0)/2 (by hand: about 3.9)", bridge(particleWall, 1e-3, 0.0).force(0.0)/2.0, 3.9, 0.02);
    check("pw seed phi=1e-3: rupture energy / (pi gamma R^2)",
          bridge(particleWall, scaledVolume(1e-3*Vp, R, SEED), 0.0).ruptureEnergy(), 0.1426657, 1e-5);

    // contact angle enters (15) and (17) (mikami_reference.py, theta = 20 deg)
    const double theta = 20.0*M_PI/180.0;
    check("pp V^=1e-2 theta=20deg: f^(0)", bridge(particleParticle, 1e-2, theta).force(0.0), 1.95762, 1e-5);
    check("pp V^=1e-2 theta=20deg: h^_c", bridge(particleParticle, 1e-2, theta).hc, 0.252057, 1e-5);

    // effective radius and volumes
    check("effective radius of equal spheres = R", effectiveRadius(R, R), R, 1e-15);
    check("effective radius 1 and 3 = 1.5", effectiveRadius(1.0, 3.0), 1.5, 1e-15);
    check("pair volume equal wet spheres = phi Vp", pairVolume(1e-2, R, 1e-2, R), 1e-2*Vp, 1e-14);
    check("pair volume wet-dry = phi Vp / 2", pairVolume(1e-2, R, 0.0, R), 0.5e-2*Vp, 1e-14);
    check("wall volume = phi Vp", wallVolume(1e-2, R), 1e-2*Vp, 1e-14);

    // mikami_wall bounded: eq. (21) with -0.012 ln V^, eqs. (19), (20), (22) as printed; the
    // values evaluated by hand from the printed equations (exp(-0.012 ln V^ + 1.2) + C at
    // contact, h^_c = 0.95 V^0.32), not from the code
    const double boundedV[]  = { 1e-6, 1e-3, 1e-2, 0.1 };
    const double boundedF0[] = { 3.91920088, 3.69725928, 3.62889048, 3.5632007 };
    const double boundedHc[] = { 0.0114215121, 0.104165429, 0.217632427, 0.454698588 };
    for (int kv = 0; kv < 4; ++kv)
    {
        const double Vh = boundedV[kv];
        char s[100];
        std::snprintf(s, sizeof(s), "pw bounded V^=%g: f^(0) (by hand)", Vh);
        check(s, bridge(particleWallBounded, Vh, 0.0).force(0.0), boundedF0[kv], 1e-8);
        std::snprintf(s, sizeof(s), "pw bounded V^=%g: h^_c of eq. (19) (by hand)", Vh);
        check(s, bridge(particleWallBounded, Vh, 0.0).hc, boundedHc[kv], 1e-8);
    }
    check("pw bounded V^=1e-3 f^(0.02) (by hand)", bridge(particleWallBounded, 1e-3, 0.0).force(0.02), 1.08549555, 1e-8);
    // bounded stays below the sphere-plate limit 4 pi R gamma cos(theta) (f^ = 4) for V^ in 1e-6 ... 0.1, theta = 0
    {
        double worst = 0.0, worstV = 0.0;
        std::printf("  bounded pw force at contact / (4 pi R gamma), theta = 0:\n");
        for (int k = 0; k <= 500; ++k)
        {
            const double Vh = std::pow(10.0, -6.0 + 5.0*k/500.0);
            const double ratio = bridge(particleWallBounded, Vh, 0.0).force(0.0)/4.0;
            if (ratio > worst) { worst = ratio; worstV = Vh; }
            if (k % 100 == 0)
                std::printf("    V^ = %-7g  f^(0) = %.4f  ratio %.4f   (seed: %.4f, ratio %.3f)\n", Vh, 4.0*ratio, ratio,
                            bridge(particleWall, Vh, 0.0).force(0.0), bridge(particleWall, Vh, 0.0).force(0.0)/4.0);
        }
        std::printf("  largest ratio %.4f at V^ = %g\n", worst, worstV);
        const bool ok = worst < 1.0;
        std::printf("%-58s %s\n", "pw bounded f^(0) < 4 for V^ in [1e-6, 0.1]", ok ? "ok" : "FAIL");
        if (!ok) ++failures;
        check("pw bounded V^=1e-3: f^(0)/4 (about 0.92)", bridge(particleWallBounded, 1e-3, 0.0).force(0.0)/4.0, 0.9243, 1e-4);
    }

    // mikami_gap: h^ = h/R (full) or h/(2R) (half), rupture distance h^_c R or 2 h^_c R
    check("scaledGap full = h/R", scaledGap(1e-5, R, FULL_GAP), 1e-5/R, 0.0);
    check("scaledGap half = h/(2R), bitwise", scaledGap(1e-5, R, HALF_GAP), 1e-5/(2.0*R), 0.0);
    check("ruptureGap half = 2 h^_c R", ruptureGap(0.1043, R, HALF_GAP), 2.0*0.1043*R, 1e-15);

    // liquid weight fraction: V = (m_i w_i + m_j w_j)/(2 rho_l); equal spheres m w/rho_l = phi V_p with phi = w rho_p/rho_l
    {
        const double rho_p = 2500.0, rho_l = 1000.0, w = 1e-3, m = rho_p*Vp;
        check("weight pair volume, equal spheres = m w/rho_l", pairVolumeFromWeight(m, w, m, w, rho_l), m*w/rho_l, 1e-15);
        check("  = phi V_p with phi = w rho_p/rho_l (2.5e-3 V_p)", pairVolumeFromWeight(m, w, m, w, rho_l),
              2.5e-3*Vp, 1e-14);
        check("weight pair volume wet-dry = m w/(2 rho_l)", pairVolumeFromWeight(m, w, m, 0.0, rho_l), 0.5*m*w/rho_l, 1e-15);
        check("weight wall volume = m w/rho_l", wallVolumeFromWeight(m, w, rho_l), m*w/rho_l, 1e-15);
    }

    std::printf("%s: %d failure(s)\n", failures ? "FAILED" : "PASSED", failures);
    return failures ? 1 : 0;
}
