"""The Lacey mixing index (Lacey 1954; as the seed paper uses it).

    M = (s0^2 - s^2) / (s0^2 - sR^2)

    s0^2 = p (1 - p)        variance of a fully segregated system
    sR^2 = p (1 - p) / n    variance of a fully random one, n = mean particles per sample
    s^2                     variance of the layer-1 fraction over the samples (about p,
                            weighted by sample size; the plain variance for equal sizes)

p is the overall fraction of layer-1 particles (counted over the particles in the
accepted samples).  Samples are blocks of a regular grid (each case's `laceyBlock`:
2 x 2 x 2 CFD cells of 4 mm in the paper's cases); only blocks holding more than `min_particles`
particles count, and at least `min_samples` such blocks are needed.  M = 0 segregated,
M = 1 random.
"""
import numpy as np


class LaceyError(ValueError):
    pass


def lacey_from_counts(n_total, n_layer1):
    """Lacey index from per-sample particle counts (all samples accepted)."""
    n_total = np.asarray(n_total, dtype=float)
    n_layer1 = np.asarray(n_layer1, dtype=float)
    if n_total.size < 2:
        raise LaceyError("the Lacey index needs at least two samples")
    if np.any(n_total <= 0) or np.any(n_layer1 < 0) or np.any(n_layer1 > n_total):
        raise LaceyError("sample counts must satisfy 0 <= n_layer1 <= n_total, n_total > 0")
    p = n_layer1.sum() / n_total.sum()
    s0 = p * (1.0 - p)
    if s0 == 0.0:
        raise LaceyError("only one layer present: the Lacey index is undefined")
    n_mean = n_total.mean()
    sR = s0 / n_mean
    # variance of the sample fractions about p, each sample weighted by its size:
    # pure samples then give exactly s0^2 (M = 0) and binomial ones have expectation
    # exactly sR^2 (M = 1) even when the sample sizes differ; equal sizes reduce it to
    # the plain variance over samples.
    s2 = np.sum(n_total * (n_layer1 / n_total - p) ** 2) / n_total.sum()
    return (s0 - s2) / (s0 - sR)


def block_counts(positions, layer1, lower, upper, block_size):
    """Count particles (and layer-1 particles) per block of a regular grid.

    positions  (N, 3) particle centres [m]
    layer1     (N,) bool, True for layer-1 particles
    lower, upper  corners of the sampled box [m]
    block_size    (3,) edge lengths of a sample block [m]
    """
    positions = np.asarray(positions, dtype=float)
    layer1 = np.asarray(layer1, dtype=bool)
    lower = np.asarray(lower, dtype=float)
    upper = np.asarray(upper, dtype=float)
    block_size = np.asarray(block_size, dtype=float)
    if np.any(block_size <= 0):
        raise LaceyError("sample block size must be positive, got %s" % block_size)
    nb = np.maximum(1, np.floor((upper - lower) / block_size + 1e-9).astype(int))
    idx = np.floor((positions - lower) / block_size).astype(int)
    inside = np.all((idx >= 0) & (idx < nb), axis=1)
    flat = np.ravel_multi_index(idx[inside].T, nb)
    total = np.bincount(flat, minlength=np.prod(nb))
    ones = np.bincount(flat, weights=layer1[inside].astype(float), minlength=np.prod(nb))
    return total, ones


def lacey_index(positions, layer1, lower, upper, block_size,
                min_particles=40, min_samples=20):
    """Lacey index of a particle set sampled on a regular grid of blocks.

    Returns (M, number of accepted samples, mean particles per sample).
    Raises LaceyError when fewer than `min_samples` blocks hold more than
    `min_particles` particles.
    """
    total, ones = block_counts(positions, layer1, lower, upper, block_size)
    keep = total > min_particles
    nsamp = int(keep.sum())
    if nsamp < min_samples:
        raise LaceyError(
            "only %d sample blocks hold more than %d particles (need %d): "
            "larger blocks: a bed case's caseParameters entry laceyBlock" % (nsamp, min_particles, min_samples))
    return lacey_from_counts(total[keep], ones[keep]), nsamp, float(total[keep].mean())
