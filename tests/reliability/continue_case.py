#!/usr/bin/python3
"""Continuing a killed run of a shipped case: cases/quickstart (its dry bed, --short settling,
0.04 s of gas, a checkpoint every 0.004 s at its own writePrecision 17) is killed with SIGKILL - the
whole job: Allrun, monitor and solver - at random moments after checkpoints, three times or
more, one of them while a checkpoint is being written, and continued each time with
`./Allrun --continue`.  The end state must be the uninterrupted run's bit for bit: the gas
fields of the last time, the last particle dump, the last LIGGGHTS restart, and
postProcessing/particles.csv (every row once, in order).

    continue_case.py serial   the kills above (Allrun, serial)
    continue_case.py np2      the run folder decomposed, mpirun -np 2 cfdDemFoam -parallel
                              killed once after a checkpoint and continued with the same
                              command after the cases' bed_continue; against the
                              uninterrupted np 2 run
    continue_case.py refuse   the refusals: a DEM script that does not read the checkpoint
                              is warned about at a fresh start and refused (naming the script,
                              the expected and the found DEM step) when continued; a start
                              time without liggghts.restart is refused, naming the last
                              complete checkpoint
"""
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.environ["CFDDEM_ROOT"], "tools"))
from cfddem.case import casekit as ck

ROOT = os.environ["CFDDEM_ROOT"]
chk = ck.Checks()
VARIANT = sys.argv[1] if len(sys.argv) > 1 else "serial"
work = ck.work_dir("continue-" + VARIANT)
TGAS, WRITE = 0.04, 0.004
DT, SETTLE = 2e-6, 0.15                       # the quickstart's DEM dt, --short settling
STEP0 = round(SETTLE / DT)
FINAL_STEP = STEP0 + round(TGAS / DT)
ENV = dict(os.environ, BED_SETTLED_ROOT=os.path.join(work, "settled"))
ARGS = ["--short", "--only", "dry", "--gas-time", str(TGAS)]
random.seed(int(os.environ.get("CFDDEM_TEST_SEED", "20261215")))


def make(name):
    """a copy of the shipped quickstart case, checkpoints every 0.004 s"""
    c = os.path.join(work, name)
    shutil.rmtree(c, ignore_errors=True)
    shutil.copytree(f"{ROOT}/cases/quickstart", c, ignore=shutil.ignore_patterns("run", "results"))
    # the checkpoint interval is a study parameter (caseParameters: Allrun writes controlDict's)
    cp = open(f"{c}/caseParameters").read()
    cp, n1 = re.subn(r"(?m)^writeInterval\s+[^;]+;", f"writeInterval   {WRITE};", cp)
    if n1 != 1:
        raise SystemExit(f"{c}: no writeInterval entry (caseParameters) to set")
    open(f"{c}/caseParameters", "w").write(cp)
    # the shipped case's own precision (every digit): what a user's continued run gets
    cd = open(f"{c}/system/controlDict").read()
    if not re.search(r"(?m)^writePrecision\s+17;", cd):
        raise SystemExit(f"{c}/system/controlDict: writePrecision is not 17: a continued run would start from "
                         f"rounded gas fields and could not equal the uninterrupted one")
    return c


def start(case, *extra, log="allrun.log"):
    """./Allrun in its own process group (killed as a whole, like a job)"""
    f = open(os.path.join(case, log), "a")
    f.write(f"\n==== ./Allrun {' '.join(ARGS + list(extra))}\n")
    f.flush()
    return subprocess.Popen(["bash", f"{case}/Allrun", *ARGS, *extra], cwd=case, env=ENV,
                            stdout=f, stderr=subprocess.STDOUT, start_new_session=True)


def complete_times(run):
    return sorted(float(d) for d in os.listdir(run)
                  if re.fullmatch(r"[0-9.e+-]+", d) and os.path.isfile(f"{run}/{d}/liggghts.restart"))


def wait_checkpoint(p, run, after):
    """wait until a checkpoint later than `after` is complete; its time (None: run ended)"""
    while p.poll() is None:
        later = [t for t in complete_times(run) if t > after + 1e-9] if os.path.isdir(run) else []
        if later:
            return later[0]
        time.sleep(0.002)
    return None


def kill_while_writing(p, run, after):
    """freeze the job as soon as a time folder later than `after` appears; if its LIGGGHTS
    restart is not complete yet the job is killed in the middle of writing the checkpoint
    (returns its time), else it runs on (None)"""
    seen = {d for d in os.listdir(run)}
    while p.poll() is None:
        new = [d for d in os.listdir(run) if d not in seen and re.fullmatch(r"[0-9.e+-]+", d)
               and float(d) > after + 1e-9]
        if new:
            os.killpg(p.pid, signal.SIGSTOP)
            d = new[0]
            if not os.path.isfile(f"{run}/{d}/liggghts.restart"):
                os.killpg(p.pid, signal.SIGKILL)
                p.wait()
                return float(d)
            os.killpg(p.pid, signal.SIGCONT)
            return None
    return None


def kill(p):
    os.killpg(p.pid, signal.SIGKILL)
    p.wait()


def same_bytes(a, b):
    return os.path.isfile(a) and os.path.isfile(b) and open(a, "rb").read() == open(b, "rb").read()


def compare_end(ref, case, field_dirs=("",)):
    """the end state of `case` against the uninterrupted `ref`, bit for bit"""
    tn = f"{TGAS:g}"
    for d in field_dirs:
        for f in ("U", "p", "phi", "voidfraction", "Ksl", "Us"):
            a, b = f"{ref}/{d}{tn}/{f}", f"{case}/{d}{tn}/{f}"
            chk.true(f"gas field {d}{tn}/{f} bit-identical to the uninterrupted run", same_bytes(a, b))
    dump = f"DEM/post/dump{FINAL_STEP:010d}.liggghts"
    chk.true(f"final particle dump {dump} bit-identical", same_bytes(f"{ref}/{dump}", f"{case}/{dump}"))
    chk.true(f"final LIGGGHTS restart {tn}/liggghts.restart bit-identical",
             same_bytes(f"{ref}/{tn}/liggghts.restart", f"{case}/{tn}/liggghts.restart"))


if VARIANT == "serial":
    ref, case = make("uninterrupted"), make("killed")
    t0 = time.time()
    p = start(ref)
    rc = p.wait()
    chk.true("uninterrupted ./Allrun: exit 0", rc == 0, f"(exit {rc}, {time.time() - t0:.0f} s; {ref}/allrun.log)")
    run_ref, run = f"{ref}/run/dry", f"{case}/run/dry"

    kills, mid, last = [], None, 0.0
    p = start(case)
    while True:
        if mid is None and len(kills) >= 1:
            # a kill while a checkpoint is being written (tried at each checkpoint until one hits)
            t = kill_while_writing(p, run, last)
            if t is not None:
                mid = t
                kills.append(("while writing", t))
                print(f"killed while writing the checkpoint {t:g}")
            else:
                last = max([last] + complete_times(run))
                if p.poll() is not None:
                    break
                continue
        else:
            t = wait_checkpoint(p, run, last)
            if t is None:
                break
            last = t
            if len(kills) >= 3 and mid is not None:
                continue
            delay = random.uniform(0.0, 0.3)
            time.sleep(delay)
            if p.poll() is not None:
                break
            kill(p)
            kills.append((f"{delay:.3f} s after", t))
            print(f"killed {delay:.3f} s after the checkpoint {t:g}")
        # continued as a user would
        p = start(case, "--continue")
    rc = p.wait()
    print("kills:", kills)
    chk.true("killed at least 3 times, one of them while a checkpoint was written",
             len(kills) >= 3 and mid is not None, f"({kills})")
    chk.true("the last ./Allrun --continue ran to the end: exit 0", rc == 0, f"(exit {rc}; {case}/allrun.log)")
    chk.true("the half-written checkpoint went to run/dry/incomplete/",
             mid is not None and os.path.isdir(f"{run}/incomplete/{mid:g}"))
    log = open(f"{run}/log.cfdDemFoam").read()
    n_cont = len(re.findall(r"DEM step \d+ of the checkpoint continued", log))
    chk.true("every continued run read its checkpoint's particles (DEM step checked)",
             n_cont >= len(kills), f"({n_cont} continued starts, {len(kills)} kills)")
    compare_end(run_ref, run)
    a = open(f"{run_ref}/postProcessing/particles.csv").read().splitlines()
    b = open(f"{run}/postProcessing/particles.csv").read().splitlines()
    times = [r.split(",")[0] for r in b[1:]]
    chk.true("particles.csv: every dump once (no duplicate rows)", len(times) == len(set(times)),
             f"({len(times)} rows, {len(set(times))} times)")
    chk.true("particles.csv identical to the uninterrupted run's (appended across the kills)",
             a == b, f"({len(a)} vs {len(b)} lines)")
    chk.true("report written over the whole run", os.path.isfile(f"{case}/results/summary.json"))

elif VARIANT == "np2":
    # the serial Allrun prepares the run folder (0.004 s of gas); it is then run in parallel
    base = make("prepared")
    p = start(base)
    rc = p.wait()
    chk.true("./Allrun prepared the run folder: exit 0", rc == 0, f"(exit {rc})")

    def np2_case(name):
        c = os.path.join(work, name)
        shutil.rmtree(c, ignore_errors=True)
        shutil.copytree(f"{base}/run/dry", c, ignore=shutil.ignore_patterns(
            "[1-9]*", "0.*", "postProcessing", "log.*", "incomplete"))
        for f in os.listdir(f"{c}/DEM/post"):
            os.remove(f"{c}/DEM/post/{f}")
        ck.foam(f"{c}/system/decomposeParDict", "dictionary",
                "numberOfSubdomains 2;\nmethod simple;\ncoeffs { n (1 1 2); }\n")
        ck.run(["decomposePar", "-force"], c, "log.decomposePar")
        return c

    def np2_start(c):
        f = open(f"{c}/log.cfdDemFoam", "a")
        return subprocess.Popen(["mpirun", "-np", "2", "--oversubscribe", ck.build_bin("cfdDemFoam"), "-parallel"],
                                cwd=c, env=ENV, stdout=f, stderr=subprocess.STDOUT, start_new_session=True)

    ref, case = np2_case("np2-uninterrupted"), np2_case("np2-killed")
    rc = np2_start(ref).wait()
    chk.true("uninterrupted mpirun -np 2: exit 0", rc == 0, f"(exit {rc})")
    p = np2_start(case)
    t = wait_checkpoint(p, case, 0.0)
    t = wait_checkpoint(p, case, t) if t is not None else None
    delay = random.uniform(0.0, 0.3)
    time.sleep(delay)
    killed = p.poll() is None
    if killed:
        kill(p)
    chk.true("np 2 run killed after a checkpoint", killed and t is not None, f"({delay:.3f} s after {t})")
    cont = subprocess.run(["bash", "-c", f'. "{ROOT}/cases/common/bedcase.sh"; bed_continue "{case}"'],
                          env=dict(ENV, BED_TSETTLE=str(SETTLE), BED_DT=str(DT)),
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    print(cont.stdout)
    chk.true("bed_continue found the checkpoint", cont.returncode == 0, f"({cont.stdout[-300:]})")
    rc = np2_start(case).wait()
    chk.true("continued mpirun -np 2 (the same command): exit 0", rc == 0, f"(exit {rc})")
    log = open(f"{case}/log.cfdDemFoam").read()
    chk.true("the continued run read its checkpoint's particles", "of the checkpoint continued" in log)
    compare_end(ref, case, field_dirs=("processor0/", "processor1/"))

elif VARIANT == "refuse":
    ref = make("finished")
    rc = start(ref).wait()
    chk.true("./Allrun: exit 0", rc == 0, f"(exit {rc})")
    run = f"{ref}/run/dry"
    # the old in.fluidize: always the settled bed
    old = f"{work}/old-script"
    shutil.rmtree(old, ignore_errors=True)
    shutil.copytree(run, old, ignore=shutil.ignore_patterns("processor*"))
    s = open(f"{old}/DEM/in.fluidize").read()
    s, n = re.subn(r'(?m)^if "\$\{cfdDemRestart\} == 1" then .*$', "read_restart    ${restart}", s)
    chk.true("in.fluidize reads the checkpoint when given one (the line replaced here)", n == 1)
    open(f"{old}/DEM/in.fluidize", "w").write(s)
    # continued from 0.02 with the old script: refused
    for d in os.listdir(old):
        if re.fullmatch(r"[0-9.e+-]+", d) and float(d) > 0.02 + 1e-9:
            shutil.rmtree(f"{old}/{d}")
    r = subprocess.run([ck.build_bin("cfdDemFoam")], cwd=old, env=ENV, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True)
    flat = re.sub(r"\s+", " ", r.stdout)
    print(flat[-900:])
    step_ck = STEP0 + round(0.02 / DT)
    chk.true("old script continued: non-zero exit", r.returncode != 0, f"(exit {r.returncode})")
    chk.true("the refusal names the script, the found and the expected DEM step",
             re.search(rf'in\.fluidize"? is at DEM step {STEP0} after it ran, but the checkpoint \S+0\.02/liggghts\.restart"?'
                       rf" was written at DEM step {step_ck}", flat) is not None)
    chk.true("the refusal says how to fix it (cfdDemRestartFile)", "read_restart ${cfdDemRestartFile}" in flat)
    chk.true("nothing written by the refused run (no time after 0.02)",
             not [d for d in os.listdir(old) if re.fullmatch(r"[0-9.e+-]+", d) and float(d) > 0.02 + 1e-9])
    # a fresh start with the old script: the warning
    fresh = f"{work}/old-fresh"
    shutil.rmtree(fresh, ignore_errors=True)
    shutil.copytree(old, fresh, ignore=shutil.ignore_patterns("0.*", "[1-9]*", "postProcessing", "log.*"))
    cd = open(f"{fresh}/system/controlDict").read()
    cd = re.sub(r"(?m)^endTime\s+[^;]+;", "endTime 0.0002;", cd)
    open(f"{fresh}/system/controlDict", "w").write(cd)
    r = subprocess.run([ck.build_bin("cfdDemFoam")], cwd=fresh, env=ENV, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True)
    flat = re.sub(r"\s+", " ", r.stdout)
    chk.true("fresh start with the old script runs (exit 0)", r.returncode == 0, f"(exit {r.returncode})")
    chk.true("... and warns at start-up that its checkpoints cannot be continued",
             "does not read the checkpoint the coupling gives it" in flat)
    # a start time whose liggghts.restart is missing (a half-written checkpoint)
    half = f"{work}/half"
    shutil.rmtree(half, ignore_errors=True)
    shutil.copytree(run, half)
    os.remove(f"{half}/0.04/liggghts.restart")
    r = subprocess.run([ck.build_bin("cfdDemFoam")], cwd=half, env=ENV, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True)
    flat = re.sub(r"\s+", " ", r.stdout)
    print(flat[-700:])
    chk.true("start time without liggghts.restart: refused (non-zero exit)", r.returncode != 0)
    chk.true("... naming the missing file and the last complete checkpoint (0.036)",
             re.search(r'start time 0\.04 .* is no checkpoint: \S+0\.04/liggghts\.restart"? is missing.*'
                       r"last complete checkpoint \(0\.036\)", flat) is not None)
else:
    raise SystemExit(f"unknown variant '{VARIANT}' (serial, np2, refuse)")

chk.done()
