"""Small LIGGGHTS scripts for the plugin tests: two spheres (or one sphere and a
plane wall) with the paper's particles, run by the launcher or by the stock
liggghts with the plugin preloaded; thermo rows come back as dicts."""
import os
import subprocess
import sys

BUILD = os.environ.get("CFDDEM_BUILD", "")
PLUGIN = os.environ.get("CFDDEM_PLUGIN", os.path.join(BUILD, "lib", "libliggghts_mikami.so"))
LAUNCHER = os.path.join(BUILD, "bin", "liggghts-mikami")
WORK = os.environ.get("CFDDEM_TEST_WORK", os.getcwd())

R = 0.5e-3
KN = 800.0


def header(ntypes=1, phi=(1e-3,), theta=(0.0,), gamma=0.073, model="hooke/stiffness",
           tangential="history", rolling=None, keywords="", box=0.004, skin=2e-4, dt=1e-7,
           procs=None, friction=0.0, restitution=1.0, wall=None, wall_keywords=None,
           read_restart=None, kn=None, damping=0.0):
    """granular set-up; wall = None | 'primitive' | 'mesh' (plane z = 0); kn [N/m] (default
    KN, k_t = 2/7 k_n) and the normal and tangential damping gamma_n = gamma_t (default none)"""
    n = ntypes
    kn = KN if kn is None else kn
    pp = lambda v: " ".join([repr(v)] * (n * n))
    pt = lambda vals: " ".join(repr(v) for v in vals)
    lines = ["atom_style sphere", "atom_modify map array", "boundary f f f", "newton off",
             "communicate single vel yes", "units si"]
    if procs:
        lines.append("processors %s" % procs)
    if read_restart:
        lines.append("read_restart %s" % read_restart)
    else:
        zlo = -0.1 * box if wall else -box
        lines += ["region box block %g %g %g %g %g %g units box" % (-box, box, -box, box, zlo, box),
                  "create_box %d box" % n]
    lines += ["neighbor %g bin" % skin, "neigh_modify delay 0",
              "fix m1 all property/global kn peratomtypepair %d %s" % (n, pp(kn)),
              "fix m2 all property/global kt peratomtypepair %d %s" % (n, pp(kn * 2.0 / 7.0)),
              "fix m3 all property/global gamman peratomtypepair %d %s" % (n, pp(float(damping))),
              "fix m4 all property/global gammat peratomtypepair %d %s" % (n, pp(float(damping))),
              "fix m5 all property/global coefficientFriction peratomtypepair %d %s" % (n, pp(friction)),
              "fix m6 all property/global youngsModulus peratomtype %s" % pt([5e6] * n),
              "fix m7 all property/global poissonsRatio peratomtype %s" % pt([0.45] * n),
              "fix m8 all property/global coefficientRestitution peratomtypepair %d %s" % (n, pp(restitution)),
              "fix m9 all property/global characteristicVelocity scalar 0.1",
              "fix m10 all property/global coefficientRollingFriction peratomtypepair %d %s" % (n, pp(0.1)),
              "fix m11 all property/global coefficientRollingViscousDamping peratomtypepair %d %s" % (n, pp(0.1)),
              "fix m12 all property/global surfaceTension scalar %r" % gamma,
              "fix m13 all property/global contactAngle peratomtype %s" % pt(theta),
              "fix m14 all property/global liquidContent peratomtype %s" % pt(phi)]
    models = "model %s tangential %s cohesion mikami" % (model, tangential)
    if rolling:
        models += " rolling_friction %s" % rolling
    lines += ["pair_style gran %s %s" % (models, keywords), "pair_coeff * *", "timestep %r" % dt]
    if wall:
        kw = keywords if wall_keywords is None else wall_keywords
        if wall == "primitive":
            lines.append("fix wall all wall/gran %s primitive type 1 zplane 0.0 %s" % (models, kw))
        else:
            stl = os.path.join(WORK, "plane.stl")
            write_plane_stl(stl, 2 * box)
            lines += ["fix cad all mesh/surface file %s type 1" % stl,
                      "fix wall all wall/gran %s mesh n_meshes 1 meshes cad %s" % (models, kw)]
    return lines


def write_plane_stl(path, half):
    """two triangles spanning z = 0, normal +z"""
    a = half
    tri = [((-a, -a, 0), (a, -a, 0), (a, a, 0)), ((-a, -a, 0), (a, a, 0), (-a, a, 0))]
    with open(path, "w") as f:
        f.write("solid plane\n")
        for t in tri:
            f.write(" facet normal 0 0 1\n  outer loop\n")
            for p in t:
                f.write("   vertex %r %r %r\n" % p)
            f.write("  endloop\n endfacet\n")
        f.write("endsolid plane\n")


def atoms(positions, radii=None, types=None, density=2500.0):
    lines = []
    for k, p in enumerate(positions):
        t = types[k] if types else 1
        lines.append("create_atoms %d single %r %r %r units box" % ((t,) + tuple(p)))
    for k in range(len(positions)):
        r = radii[k] if radii else R
        lines += ["group a%d id %d" % (k + 1, k + 1),
                  "set atom %d diameter %r density %r" % (k + 1, 2 * r, density)]
    return lines


def monitor(natoms, every=1, extra=()):
    """thermo columns: step, x/vx/fx of each atom (and z, vz, fz), live bridge counts"""
    cols = ["step"]
    lines = ["compute nb all reduce sum f_liquidBridges[1]",
             "compute nw all reduce sum f_liquidBridges[2]"]
    for k in range(1, natoms + 1):
        for q in ("x", "z", "vx", "vz", "fx", "fz"):
            lines.append("variable %s%d equal %s[%d]" % (q, k, q, k))
            cols.append("v_%s%d" % (q, k))
    cols += ["c_nb", "c_nw"] + list(extra)
    lines += ["thermo_style custom %s" % " ".join(cols), "thermo %d" % every,
              "thermo_modify format float %.17g norm no lost ignore"]
    return lines


def run(lines, name, np=1, preload=False, expect_error=False):
    """run a script; returns (list of thermo-row dicts per run, log text)"""
    script = os.path.join(WORK, "in.%s" % name)
    log = os.path.join(WORK, "log.%s" % name)
    with open(script, "w") as f:
        f.write("\n".join(lines) + "\n")
    exe = ["/usr/bin/liggghts"] if preload else [LAUNCHER]
    # -screen to a file, not none: LIGGGHTS' STL reader prints to the screen unchecked
    cmd = exe + ["-in", script, "-log", log, "-screen", os.path.join(WORK, "screen.%s" % name)]
    env = dict(os.environ)
    if preload:
        env["LD_PRELOAD"] = PLUGIN
    if np > 1:
        mpi = ["mpirun", "-np", str(np), "--oversubscribe"]
        if preload:
            mpi += ["-x", "LD_PRELOAD"]
        cmd = mpi + cmd
    p = subprocess.run(cmd, cwd=WORK, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, timeout=300)
    text = open(log, errors="replace").read() if os.path.exists(log) else ""
    # an expected error must stop LIGGGHTS (non-zero exit): "ERROR" in a log that went on
    # would not show a refusal
    if (p.returncode != 0) != expect_error:
        sys.stdout.write(p.stdout[-3000:] + text[-3000:])
        raise RuntimeError("%s: liggghts exited with %d%s" % (name, p.returncode,
                           " (an error was expected)" if expect_error else ""))
    return parse_thermo(text), text + p.stdout


def parse_thermo(text):
    runs, cols, rows = [], None, None
    for line in text.splitlines():
        w = line.split()
        if w and w[0] == "Step":
            cols, rows = w, []
            continue
        if cols is not None:
            if w and w[0] == "Loop":
                runs.append(rows)
                cols = None
                continue
            try:
                vals = [float(v) for v in w]
            except ValueError:
                continue
            if len(vals) == len(cols):
                rows.append(dict(zip(cols, vals)))
    return runs


class Checks:
    """collects pass/fail lines; each prints the figure and its reference"""

    def __init__(self):
        self.failed = 0

    def close(self, what, value, reference, rtol, atol=0.0):
        err = abs(value - reference)
        ok = err <= rtol * abs(reference) + atol
        rel = err / abs(reference) if reference else err
        print("%-64s %.9g  reference %.9g  rel.err %.2e  %s" % (what, value, reference, rel, "ok" if ok else "FAIL"))
        self.failed += 0 if ok else 1
        return ok

    def true(self, what, cond, detail=""):
        print("%-64s %s  %s" % (what, detail, "ok" if cond else "FAIL"))
        self.failed += 0 if cond else 1
        return cond

    def finish(self):
        print("PASSED" if not self.failed else "FAILED: %d check(s)" % self.failed)
        sys.exit(1 if self.failed else 0)
