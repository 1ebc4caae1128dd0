"""Independent evaluation of the seed paper's liquid-bridge equations (14)-(22).

Written from the paper's text, not from the plugin: used by the plugin tests as
the reference force, rupture distance and rupture energy.

  f^ = exp(A h^ + B) + C,  h^ = h/R,  f^ = f/(pi R gamma)
  seed scaling V^ = V/(pi R^3) (as printed), original V^ = V/R^3
"""
import math

# (hc_theta, hc_0, hc_exp), (A_pre, A_exp), (B_theta_ln, B_theta_0, B_ln, B_0), (C_ln, C_0)
PP = dict(hc=(0.62, 0.99, 0.34), A=(-1.1, -0.53), B=(-0.34, -0.96, -0.019, 0.48), C=(0.0042, 0.078))   # (15)-(18)
PW = dict(hc=(0.22, 0.95, 0.32), A=(-1.9, -0.51), B=(-0.016, -0.76, -0.12, 1.2), C=(0.013, 0.18))      # (19)-(22)
# mikami_wall bounded: eq. (21) with -0.012 ln V^ (the decimal-slip reading)
PW_BOUNDED = dict(PW, B=(-0.016, -0.76, -0.012, 1.2))

GAMMA = 0.073      # N/m, Table I
R = 0.5e-3         # m, d = 1 mm
RHO = 2500.0       # kg/m3


def vhat(V, R, scaling="seed"):
    return V / (math.pi * R**3) if scaling == "seed" else V / R**3


def coefficients(Vh, theta=0.0, geometry="pp", wall="seed"):
    c = PP if geometry == "pp" else (PW_BOUNDED if wall == "bounded" else PW)
    ln = math.log(Vh)
    hc = (c["hc"][0] * theta + c["hc"][1]) * Vh ** c["hc"][2]
    A = c["A"][0] * Vh ** c["A"][1]
    B = (c["B"][0] * ln + c["B"][1]) * theta**2 + c["B"][2] * ln + c["B"][3]
    C = c["C"][0] * ln + c["C"][1]
    return hc, A, B, C


def fhat(hh, Vh, theta=0.0, geometry="pp", wall="seed"):
    """dimensionless force at dimensionless gap hh (0 for hh >= hc^)"""
    hc, A, B, C = coefficients(Vh, theta, geometry, wall)
    if hh >= hc:
        return 0.0
    return math.exp(A * max(hh, 0.0) + B) + C


def gap_scale(gap="full"):
    """h^ = h/(s R): s = 1 for the full surface-to-surface gap, 2 for the half gap"""
    return 2.0 if gap == "half" else 1.0


def force(h, V, Reff, gamma=GAMMA, theta=0.0, geometry="pp", scaling="seed", gap="full", wall="seed",
          overlap="hold", depth=None):
    """capillary force [N] at gap h [m]; Reff as documented (pp: 2RiRj/(Ri+Rj), pw: Ri).
    Overlapping surfaces (h < 0): f(0) (hold), 0 (none) or f(0) (1 - overlap/depth) down to
    zero at the overlap depth (ramp)."""
    if h < 0 and overlap == "none":
        return 0.0
    if h < 0 and overlap == "ramp":
        return max(0.0, 1.0 + h / depth) * force(0.0, V, Reff, gamma, theta, geometry, scaling, gap, wall)
    Vh = vhat(V, Reff, scaling)
    return math.pi * Reff * gamma * fhat(h / (gap_scale(gap) * Reff), Vh, theta, geometry, wall)


def rupture_distance(V, Reff, theta=0.0, geometry="pp", scaling="seed", gap="full"):
    return coefficients(vhat(V, Reff, scaling), theta, geometry)[0] * Reff * gap_scale(gap)


def weight_pair_volume(m_i, w_i, m_j, w_j, rho_l):
    """bridge volume from the liquid weight fraction: (m_i w_i + m_j w_j)/(2 rho_l)"""
    return 0.5 * (m_i * w_i + m_j * w_j) / rho_l


def weight_wall_volume(m_i, w_i, rho_l):
    return m_i * w_i / rho_l


def rupture_energy(V, Reff, gamma=GAMMA, theta=0.0, geometry="pp", scaling="seed", n=200000):
    """integral of f_cap from h = 0 to h_c, by the trapezoidal rule (independent of any closed form)"""
    hc = rupture_distance(V, Reff, theta, geometry, scaling)
    Vh = vhat(V, Reff, scaling)
    hcd, A, B, C = coefficients(Vh, theta, geometry)
    dh = hc / n
    s = 0.0
    for k in range(n + 1):
        h = k * dh
        f = math.pi * Reff * gamma * (math.exp(A * h / Reff + B) + C)
        s += f * (0.5 if k in (0, n) else 1.0)
    return s * dh


def sphere_volume(R):
    return 4.0 / 3.0 * math.pi * R**3


def pair_volume(phi_i, Ri, phi_j, Rj):
    return 0.5 * (phi_i * sphere_volume(Ri) + phi_j * sphere_volume(Rj))


def mass(R=R, rho=RHO):
    return rho * sphere_volume(R)
