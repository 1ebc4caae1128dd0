"""Lacey index against hand-computed values on synthetic particle sets."""
import os
import sys
import numpy as np

sys.path.insert(0, os.path.join(os.environ.get("CFDDEM_ROOT", "../.."), "tools"))
from cfddem.post.lacey import lacey_index, lacey_from_counts, LaceyError  # noqa: E402

failures = []


def check(name, value, ref, tol):
    ok = abs(value - ref) <= tol
    print("%-4s %-48s M = %.6f  reference %.6f  (tol %.1e)" % ("ok" if ok else "FAIL", name, value, ref, tol))
    if not ok:
        failures.append(name)


rng = np.random.default_rng(12345)
# a bed 64 x 8 x 40 mm, blocks 8 x 8 x 8 mm -> 8 x 1 x 5 = 40 blocks
lower, upper, block = np.zeros(3), np.array([0.064, 0.008, 0.040]), np.full(3, 0.008)
N = 8000
pos = rng.uniform(lower, upper, size=(N, 3))

# 1. fully segregated: layer 1 fills the lower 24 mm (3 block rows), layer 2 the upper 16 mm.
#    Every block is pure, s^2 = p(1-p) = s0^2, M = 0 exactly.
seg = pos[:, 2] < 0.024
M, ns, nmean = lacey_index(pos, seg, lower, upper, block)
check("fully segregated (block-aligned interface)", M, 0.0, 1e-12)

# 2. random mixture: labels drawn independently with p = 0.5.  E[s^2] = p(1-p)/n for
#    binomial samples; with 40 samples of ~200 particles the sampling error of s^2
#    (relative sqrt(2/39) = 0.23) moves M by 0.23/(n-1) ~ 1.2e-3, so 0.01 is 8 sigma.
rand = rng.random(N) < 0.5
M, ns, nmean = lacey_index(pos, rand, lower, upper, block)
check("random mixture, p = 0.5", M, 1.0, 0.01)

# 3. known partial mixture from counts: 20 samples of 50 particles, half with 38 layer-1
#    particles (fraction 0.76), half with 12 (0.24).  p = 0.5, s^2 = 0.26^2 = 0.0676,
#    s0^2 = 0.25, sR^2 = 0.25/50 = 0.005  =>  M = (0.25 - 0.0676)/(0.25 - 0.005) = 0.744490
M = lacey_from_counts([50] * 20, [38] * 10 + [12] * 10)
check("partial mixture from counts (hand value)", M, (0.25 - 0.0676) / 0.245, 1e-12)

# 4. the same partial mixture built from particle positions: 40 blocks, 100 particles each,
#    layer-1 fraction 0.7 in the lower 20 blocks and 0.3 in the upper 20:
#    p = 0.5, s^2 = 0.04, sR^2 = 0.0025 => M = 0.21/0.2475 = 0.848485
pts, lab = [], []
for i in range(8):
    for k in range(5):
        c = np.array([i + 0.5, 0.5, k + 0.5]) * 0.008
        frac = 0.7 if k < 2 or (k == 2 and i < 4) else 0.3
        n1 = int(round(frac * 100))
        pts.append(c + rng.uniform(-0.0039, 0.0039, size=(100, 3)))
        lab.append(np.arange(100) < n1)
M, ns, nmean = lacey_index(np.vstack(pts), np.concatenate(lab), lower, upper, block)
check("partial mixture from positions (hand value)", M, 0.21 / 0.2475, 1e-12)
assert ns == 40 and nmean == 100, (ns, nmean)

# 5. too few populated samples must raise, not return a number
try:
    lacey_index(pos[:500], rand[:500], lower, upper, block)
    print("FAIL too few samples did not raise"); failures.append("too few samples")
except LaceyError as e:
    print("ok   too few samples raises: %s" % e)

print("%d passed, %d failed" % (5 - len(failures), len(failures)))
sys.exit(1 if failures else 0)
