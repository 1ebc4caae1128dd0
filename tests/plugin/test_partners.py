"""mikami_partners on: the live particle-particle bridge pairs per atom
(fix property/atom bridgePartners, 16 columns of partner ids, 0 = empty) and the
live wall bridges per wet wall (fix property/atom wallBridges, column k = k-th
fix wall/gran with cohesion mikami, 1 = bridged this step).

Static scene, no gravity, 2 steps (box split at x = 0 by `processors 2 1 1`):
  atoms 1-2-3   a chain of touching spheres across x = 0 (pair 1-2 across the ranks)
  atoms 4-5     a separate touching pair
  atom 6        alone
  atom 7        on the wet floor (wall 1, zplane 0)
  atom 8        in the corner of the floor and the wet wall x = +3.5 mm (walls 1 and 2)
  atom 9        touching the dry wall x = -3.5 mm (no cohesion mikami: no column)
Checks, serial and mpirun -np 2: the dumped partner columns give exactly the
expected pairs, the empty slots are 0, the pp counts agree; the wall columns; with
mikami_partners off (the default) no bridgePartners fix and the same trajectory
bit for bit; the keyword on a wall is refused.  Overflow: a large sphere touched by
18 small ones counts 18 bridges and lists 16 of them.
mikami_partners_every N: two spheres approaching touch first at step 4; recorded every 2
steps and dumped every 2, the dumps of steps 0, 2, 4, 6 are those of recording every
step, bit for bit (the pair appears at step 4, not at 3, so a recording one step off
would show); the static scene's walls flag their bridges on those steps too; a dump
every 3 is refused by LIGGGHTS ("not computed at compatible times"), and so are N = 0,
N = 1.5 and N without mikami_partners on.
"""
import os
import sys

import liggghts_run as L
import mikami_reference as M

sys.path.insert(0, os.path.join(os.environ.get("CFDDEM_ROOT", "../.."), "tools"))
from cfddem.post.dumps import read_dump  # noqa: E402

R = M.R
D = 2 * R - 1e-7              # touching with an overlap of 0.1 um
MODELS = "model hooke/stiffness tangential history cohesion mikami"

POSITIONS = [(-0.5 * D, 0.0, 2e-3), (0.5 * D, 0.0, 2e-3), (1.5 * D, 0.0, 2e-3),      # 1-2-3
             (-2.5 * D, -2e-3, 2e-3), (-1.5 * D, -2e-3, 2e-3),                      # 4-5
             (0.0, 2e-3, 2e-3),                                                     # 6
             (-2e-3, 2.5e-3, R - 1e-7),                                             # 7
             (3.5e-3 - (R - 1e-7), -2.5e-3, R - 1e-7),                              # 8
             (-3.5e-3 + (R - 1e-7), 2.5e-3, 2e-3)]                                  # 9
PAIRS = {(1, 2), (2, 3), (4, 5)}
WALLS = {7: (1, 0), 8: (1, 1)}          # atom: (wall 1, wall 2) flags; others 0


def script(partners="on", procs=None, name="partners", extra_dump=True):
    kw = "mikami_partners %s" % partners if partners else ""
    lines = L.header(keywords=kw, dt=1e-9, procs=procs)
    lines += ["fix wall1 all wall/gran %s primitive type 1 zplane 0.0" % MODELS,
              "fix wall0 all wall/gran model hooke/stiffness tangential history primitive type 1 xplane -0.0035",
              "fix wall2 all wall/gran %s primitive type 1 xplane 0.0035" % MODELS]
    lines += L.atoms(POSITIONS) + ["fix integr all nve/sphere"]
    cols = "id x y z vx vy vz f_liquidBridges[1] f_liquidBridges[2]"
    if extra_dump:
        cols += " " + " ".join("f_bridgePartners[%d]" % k for k in range(1, 17))
        cols += " f_wallBridges[1] f_wallBridges[2]"
    dump = os.path.join(L.WORK, "dump.%s" % name)
    lines += ["dump d all custom 2 %s %s" % (dump, cols),
              "dump_modify d sort id format \"%s\"" % " ".join(["%d"] + ["%.17g"] * (len(cols.split()) - 1)),
              "thermo 1", "run 2"]
    return lines, dump


def snapshots(path):
    """{step: {id: {column: value}}} of every snapshot of a dump file (the project's reader)"""
    out = {}
    for snap in read_dump(path):
        ids = snap.col("id")
        out[snap.step] = {int(i): dict(zip(snap.columns, (float(v) for v in row))) for i, row in zip(ids, snap.data)}
    return out


def last_snapshot(path):
    """{id: {column: value}} of the last snapshot of a dump file"""
    steps = snapshots(path)
    return steps[max(steps)]


def check_partners(c, label, snap):
    pairs, ok_empty, ok_count = set(), True, True
    for i, row in snap.items():
        slots = [row["f_bridgePartners[%d]" % k] for k in range(1, 17)]
        ids = [int(s) for s in slots if s != 0]
        ok_empty &= all(s == 0 for s in slots[len(ids):])          # filled from slot 1 on
        ok_count &= len(ids) == row["f_liquidBridges[1]"]
        for j in ids:
            pairs.add((min(i, j), max(i, j)))
    listed_by_both = all(
        any(snap[a]["f_bridgePartners[%d]" % k] == b for k in range(1, 17)) and
        any(snap[b]["f_bridgePartners[%d]" % k] == a for k in range(1, 17)) for a, b in PAIRS)
    c.true("%s: the partner columns give exactly the pairs %s" % (label, sorted(PAIRS)), pairs == PAIRS,
           str(sorted(pairs)))
    c.true("%s: each pair listed by both atoms" % label, listed_by_both)
    c.true("%s: slots filled from 1, the rest 0; as many as f_liquidBridges[1]" % label, ok_empty and ok_count)
    walls = {i: (row["f_wallBridges[1]"], row["f_wallBridges[2]"]) for i, row in snap.items()}
    expected = {i: WALLS.get(i, (0, 0)) for i in snap}
    c.true("%s: wallBridges columns (wet floor, wet wall x = +3.5 mm; dry wall none)" % label, walls == expected,
           str({i: w for i, w in walls.items() if w != (0, 0)}))
    c.true("%s: f_liquidBridges[2] = number of wet walls touched" % label,
           all(snap[i]["f_liquidBridges[2]"] == sum(expected[i]) for i in snap))


def overflow(c):
    """a sphere of 1.5 mm radius touched by 18 of 0.5 mm: 18 live bridges, 16 slots"""
    import math
    n, Rc, Rs = 18, 1.5e-3, 0.5e-3
    pos = [(0.0, 0.0, 0.0)]
    for k in range(n):                              # Fibonacci points on the sphere
        z = 1 - (2 * k + 1) / n
        phi = k * math.pi * (3 - math.sqrt(5))
        rho = math.sqrt(1 - z * z)
        d = Rc + Rs - 1e-7
        pos.append((d * rho * math.cos(phi), d * rho * math.sin(phi), d * z))
    lines = L.header(keywords="mikami_partners on", dt=1e-9)
    lines += L.atoms(pos, radii=[Rc] + [Rs] * n) + ["fix integr all nve/sphere"]
    cols = "id f_liquidBridges[1] " + " ".join("f_bridgePartners[%d]" % k for k in range(1, 17))
    dump = os.path.join(L.WORK, "dump.overflow")
    lines += ["dump d all custom 2 %s %s" % (dump, cols), "dump_modify d sort id", "run 2"]
    L.run(lines, "overflow")
    snap = last_snapshot(dump)
    centre = [int(snap[1]["f_bridgePartners[%d]" % k]) for k in range(1, 17)]
    c.true("overflow: the centre counts 18 live bridges", snap[1]["f_liquidBridges[1]"] == n,
           "%g" % snap[1]["f_liquidBridges[1]"])
    c.true("overflow: its 16 slots hold 16 distinct ids of its partners", len(set(centre)) == 16 and
           set(centre) <= set(range(2, n + 2)), str(sorted(centre)))
    c.true("overflow: every small sphere lists the centre", all(snap[i]["f_bridgePartners[1]"] == 1 and
                                                                  snap[i]["f_liquidBridges[1]"] == 1
                                                                  for i in range(2, n + 2)))


def approaching(every, dump_every, name, partners="on", expect_error=False):
    """two spheres 7 nm apart closing at 2 nm per step (dt 1e-7 s, 0.01 m/s each): the
    surfaces touch first at step 4 and the bridge forms there; 6 steps"""
    gap, v = 7e-9, 0.01
    x = R + gap / 2
    kw = "mikami_partners %s" % partners
    if every is not None:
        kw += " mikami_partners_every %s" % every
    lines = L.header(keywords=kw, dt=1e-7) + L.atoms([(-x, 0.0, 0.0), (x, 0.0, 0.0)])
    lines += ["velocity a1 set %r 0.0 0.0 units box" % v, "velocity a2 set %r 0.0 0.0 units box" % -v,
              "fix integr all nve/sphere"]
    cols = "id x vx f_liquidBridges[1] f_bridgePartners[1] f_bridgePartners[2]"
    dump = os.path.join(L.WORK, "dump.%s" % name)
    lines += ["dump d all custom %d %s %s" % (dump_every, dump, cols),
              "dump_modify d sort id format \"%s\"" % " ".join(["%d"] + ["%.17g"] * (len(cols.split()) - 1)),
              "thermo 1", "run 6"]
    _, log = L.run(lines, name, expect_error=expect_error)
    return (None if expect_error else snapshots(dump)), log


def every_n(c):
    each, _ = approaching(None, 1, "every1")
    c.true("every step: no partner at step 3, the pair 1-2 at step 4 (the scene tells the steps apart)",
           each[3][1]["f_bridgePartners[1]"] == 0 and each[4][1]["f_bridgePartners[1]"] == 2
           and each[4][2]["f_bridgePartners[1]"] == 1,
           "step 3: %g, step 4: %g" % (each[3][1]["f_bridgePartners[1]"], each[4][1]["f_bridgePartners[1]"]))
    second, _ = approaching(2, 2, "every2")
    c.true("mikami_partners_every 2, dump every 2: steps 0, 2, 4, 6 dumped", sorted(second) == [0, 2, 4, 6],
           str(sorted(second)))
    c.true("mikami_partners_every 2: those dumps are the every-step ones, every column bit for bit",
           all(second[t] == each[t] for t in second))
    # each refusal by its own message (the keyword alone is in every log: LIGGGHTS echoes the
    # input; and with partners off the dump's partner columns fail on their own)
    for n, dump_every, partners, what, want in (
            (2, 3, "on", "a dump every 3 steps of partners recorded every 2", "not computed at compatible times"),
            (0, 1, "on", "mikami_partners_every 0", "mikami_partners_every 0: need a whole number of steps >= 1"),
            (1.5, 1, "on", "mikami_partners_every 1.5", "mikami_partners_every 1.5: need a whole number of steps >= 1"),
            (2, 2, "off", "mikami_partners_every 2 with mikami_partners off",
             "mikami_partners_every 2 without mikami_partners on: there are no partners to record")):
        _, log = approaching(n, dump_every, "every-bad", partners=partners, expect_error=True)
        c.true("%s: refused" % what, "ERROR" in log and want in log,
               next((l for l in log.splitlines() if "ERROR" in l), "no ERROR"))


def main():
    c = L.Checks()
    overflow(c)
    every_n(c)
    lines, dump = script(name="serial")
    L.run(lines, "serial")
    serial = last_snapshot(dump)
    c.true("serial: 9 atoms dumped", len(serial) == 9)
    check_partners(c, "serial", serial)

    lines, dump = script(procs="2 1 1", name="np2")
    _, log = L.run(lines, "np2", np=2)
    c.true("np 2: 2 by 1 by 1 processor grid", "2 by 1 by 1 MPI processor grid" in log)
    np2 = last_snapshot(dump)
    check_partners(c, "np 2", np2)
    c.true("np 2: atom 1 and its partner 2 on different ranks (x1 < 0 < x2)", np2[1]["x"] < 0 < np2[2]["x"])
    # recorded every 2 steps (the dump's 2): the walls write their flags on those steps too
    lines, dump = script(partners="on mikami_partners_every 2", name="every2walls")
    L.run(lines, "every2walls")
    every2 = last_snapshot(dump)
    check_partners(c, "mikami_partners_every 2", every2)
    c.true("mikami_partners_every 2: the step-2 snapshot (partners, wall flags, counts) is the every-step one",
           every2 == serial)

    # off (the default): no partner fix, the same trajectory bit for bit
    lines, dump = script(partners=None, name="default", extra_dump=False)
    L.run(lines, "default")
    off = last_snapshot(dump)
    same = all(off[i][q] == serial[i][q] for i in off for q in ("x", "y", "z", "vx", "vy", "vz"))
    c.true("default (mikami_partners off): same positions and velocities, bitwise", same)
    lines, _ = script(partners="off", name="offdump")
    _, log = L.run(lines, "offdump", expect_error=True)
    c.true("mikami_partners off: no fix bridgePartners to dump", "ERROR" in log and "Could not find dump custom fix ID" in log)
    lines, _ = script(name="wallkw")
    lines = [l + " mikami_partners on" if l.startswith("fix wall1") else l for l in lines]
    _, log = L.run(lines, "wallkw", expect_error=True)
    c.true("mikami_partners on a wall: refused (a pair-style keyword)",
           "ERROR" in log and "mikami_partners and mikami_partners_every belong to the pair style" in log)
    c.finish()


if __name__ == "__main__":
    main()
