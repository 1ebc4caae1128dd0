#!/usr/bin/python3
"""The paper's speed benchmark (tests/benchmarks/paper_speed.py, `./cfddem bench paper-speed`)
refuses, before anything is built or run, the beds and options it would otherwise measure as
something they are not.

`--developed-beds RUN@T` and `--bed RUN@T` run a finished run's own checkpoint with the shipped
case's scripts at the benchmark's setting (dt 1e-5 s, couplingInterval 20, k_n 640 N/m). A run
of another setting or of another bed would come out as a figure of the paper's bed at that
setting, so each is refused with a message naming the run's inputs.json and the entry. Here,
on run folders made for the purpose (an inputs.json as the cases' Allrun writes it, time folders
with or without a liggghts.restart):
  - a good dry and a good wet run are accepted, with the label and checkpoint the study would use;
  - each bad one (no @T, no run folder, a checkpoint without liggghts.restart, a time that is
    not a number, another dt, couplingInterval, k_n, cells or gas velocity, a wet run without
    its liquid content, a variant that is neither) stops with exit 1 and its message;
  - so do the options that cannot go together (the same bed twice, two studies, --bed without
    --levers, --bed against --variant, a ranks'-cut lever serially, an unknown lever);
  - none of them writes into --out or creates the benchmark's work folder.
"""
import json
import os
import shutil
import signal
import subprocess
import sys

root = os.environ.get("CFDDEM_ROOT", os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
sys.path.insert(0, os.path.join(root, "tools"))
from cfddem.case import casekit as ck  # noqa: E402

chk = ck.Checks()
work = ck.work_dir("benchmark-refusals")
script = os.path.join(root, "tests", "benchmarks", "paper_speed.py")
out = os.path.join(work, "out")
build = os.path.join(work, "build")     # CFDDEM_BUILD: the study's work folder would be build/paper-speed
os.makedirs(out)
os.makedirs(build)

# an inputs.json as the paper cases' Allrun writes it (the keys the benchmark reads), at the
# benchmark's setting and the shipped bed
DRY = {"variant": "dry", "demTimeStep": 1e-05, "couplingInterval": 20, "normalStiffness": 640,
       "nParticles": 25000, "particleDiameter": 0.001, "particleDensity": 2500,
       "bedSize": "0.064 0.008 0.8", "cells": "16 2 200", "gasVelocity": 1.6}
WET = dict(DRY, variant="wet", liquidContent="1e-5 1e-5", bridgeConvention="no-overlap")


def run_folder(name, inputs, checkpoints=("0", "1", "2"), restart=True):
    d = os.path.join(work, name)
    os.makedirs(d)
    json.dump(inputs, open(os.path.join(d, "inputs.json"), "w"), indent=1)
    for t in checkpoints:
        os.makedirs(os.path.join(d, t))
        if restart and t != "0":
            open(os.path.join(d, t, "liggghts.restart"), "wb").write(b"not read before the study runs")
    return d


dry = run_folder("dry", DRY)
wet = run_folder("wet", WET)

# the good ones: what the study would measure
sys.path.insert(0, os.path.dirname(script))
sys.dont_write_bytecode = True     # no __pycache__ beside the benchmark
import paper_speed  # noqa: E402


def accepted(spec):
    try:
        return paper_speed.developed_run_bed(spec)
    except SystemExit as e:
        chk.true(spec + " accepted", False, "(refused: %s)" % e)
        return "", {}, "", {}


label, fields, restart, _ = accepted(dry + "@2")
chk.true("a good dry run is accepted", label == "dry, 2 s of gas" and fields.get("variant") == "dry"
         and restart == os.path.join(dry, "2", "liggghts.restart"), "%r, %s" % (label, restart))
label, fields, restart, _ = accepted(wet + "@1")
chk.true("a good wet run is accepted with its liquid and bridge reading",
         label == "phi 1e-5 no-overlap, 1 s of gas" and fields.get("liquid") == "1e-5 1e-5"
         and fields.get("convention") == "no-overlap" and restart == os.path.join(wet, "1", "liggghts.restart"),
         "%r" % label)


def refused(name, args, *expect):
    """the benchmark stops with exit 1 and a message holding each of `expect`, within seconds,
    before it writes anything"""
    env = dict(os.environ, CFDDEM_BUILD=build, PYTHONDONTWRITEBYTECODE="1")
    # its own process group: a bed that is not refused starts the study's runs, which a
    # timeout must stop with the benchmark
    p = subprocess.Popen([sys.executable, script, "--out", out] + args, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=env, start_new_session=True)
    try:
        _, err = p.communicate(timeout=20)     # a refusal takes about 0.3 s
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        _, err = p.communicate()
    msg = (err.strip().splitlines() or [""])[-1]
    ok = p.returncode == 1 and all(e in msg for e in expect) and "Traceback" not in err
    chk.true(name + " refused", ok, "(exit %d: %r)" % (p.returncode, msg[:300]))
    chk.true(name + ": nothing written", not os.listdir(out) and not os.listdir(build))
    for d in (out, build):      # a failure here does not fail the checks after it
        shutil.rmtree(d)
        os.makedirs(d)


def bad(name, **change):
    inputs = dict(DRY, **change)
    for k, v in change.items():
        if v is None:
            del inputs[k]
    return run_folder(name, inputs)


dry_inputs = os.path.join(dry, "inputs.json")
refused("no @T", ["--developed-beds", dry], "--developed-beds", "give RUN@T")
refused("no run folder", ["--developed-beds", os.path.join(work, "nowhere") + "@2"],
        "nowhere/inputs.json", "not a run folder")
refused("no restart at T", ["--developed-beds", run_folder("norestart", DRY, restart=False) + "@2"],
        "no checkpoint 2 with a liggghts.restart", "its checkpoints: none")
refused("a checkpoint not written", ["--developed-beds", dry + "@3"], "no checkpoint 3", "its checkpoints: 1 2")
refused("T not a number", ["--developed-beds", dry + "@two"], "no checkpoint two")
refused("another dt", ["--developed-beds", bad("dt", demTimeStep=5e-6) + "@2"],
        "dt/inputs.json", "demTimeStep 5e-06, the study's is 1e-05")
refused("another couplingInterval", ["--developed-beds", bad("ci", couplingInterval=10) + "@2"],
        "couplingInterval 10, the study's is 20")
refused("another k_n", ["--developed-beds", bad("kn", normalStiffness=800) + "@2"],
        "normalStiffness 800, the study's is 640")
refused("another mesh", ["--developed-beds", bad("cells", cells="16 2 100") + "@2"],
        "cells 16 2 100, the study's is 16 2 200")
refused("another gas velocity", ["--developed-beds", bad("u", gasVelocity=1.2) + "@2"],
        "gasVelocity 1.2, the study's is 1.6")
refused("an entry missing", ["--developed-beds", bad("nokn", normalStiffness=None) + "@2"],
        "no number for normalStiffness")
refused("a variant neither dry nor wet", ["--developed-beds", bad("moist", variant="moist") + "@2"],
        "variant 'moist', not dry or wet")
nophi = run_folder("nophi", dict(WET, liquidContent=""))
refused("a wet run without its liquid", ["--developed-beds", nophi + "@2"], "no liquidContent or bridgeConvention")
refused("the same bed twice", ["--developed-beds", dry + "@2", run_folder("dry-again", DRY) + "@2"],
        "the same bed given twice: dry, 2 s of gas")
refused("two studies", ["--developed-beds", dry + "@2", "--levers"], "--developed-beds and --levers",
        "one study per invocation")
refused("--bed without --levers", ["--bed", dry + "@2"], "--bed goes with --levers")
refused("--bed against --variant", ["--levers", "--bed", wet + "@2", "--variant", "dry"],
        "is a wet run, not --variant dry")
refused("a bad --bed", ["--levers", "--bed", bad("dt-bed", demTimeStep=2e-5) + "@2"], "--bed",
        "demTimeStep 2e-05")
refused("a ranks' cut serially", ["--levers", "--only", "cut in depth (1 2 1)"],
        "cut the ranks", "add --np 2")
refused("an unknown lever", ["--levers", "--only", "skin 1 m"], "unknown lever(s) ['skin 1 m']")

shutil.rmtree(work)
chk.done()
