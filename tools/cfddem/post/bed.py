"""Bed statistics of one particle snapshot."""
import numpy as np


def bed_height(z, radius):
    """Bed height [m]: the height below which 99 % of the particle centres lie (robust
    to a few ejected particles), plus the mean radius to reach the top surface."""
    if len(z) == 0:
        return float("nan")
    return float(np.percentile(z, 99.0) + np.mean(radius))


def mean_kinetic_energy(vel, radius, density):
    """Mean translational kinetic energy per particle [J]."""
    m = density * 4.0 / 3.0 * np.pi * radius ** 3
    return float(np.mean(0.5 * m * np.sum(vel * vel, axis=1))) if len(radius) else float("nan")
