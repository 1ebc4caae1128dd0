#!/usr/bin/python3
"""Convert a CFDEMcoupling-style constant/couplingProperties into this project's.

usage: cfddem import-cfdem [--dry-run] <case>       (also: import_cfdem.py ...)
  --dry-run   print the new couplingProperties, write nothing

<case> is the OpenFOAM case folder (or a CFDEM tutorial folder holding CFD/).  The
original is kept as constant/couplingProperties.cfdem and the new file (couplingModel
liggghts, demScript, couplingInterval, voidage, drag, modelType, ...) takes its place.
Every CFDEM entry is mapped, dropped with a printed note, or refused; the DEM script
named by twoWayMPIProps/liggghtsPath must carry `fix ... couple/cfd couple_every N mpi`
with N = couplingInterval and a `couple/cfd/force` fix.  On any error nothing is written,
each error names the file and the entry, and the exit code is 1.  The table of keys is
docs/cfdem-migration.md.  Standard library only.
"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))  # tools/
from cfddem.case import foamdict  # noqa: E402


class ParseError(Exception):
    pass


# ---------------------------------------------------------------- dictionary reader

def tokenize(text, path):
    """(kind, value, line) with kind word / string / punct; comments removed
    (foamdict's tokens, classified)."""
    try:
        toks = foamdict.tokens(text, path)
    except foamdict.DictError as e:
        raise ParseError(str(e))
    out = []
    for tok, line in toks:
        if tok.startswith('"'):
            out.append(("string", tok[1:-1], line))
        elif tok in "{}()[];":
            out.append(("punct", tok, line))
        else:
            out.append(("word", tok, line))
    return out


class Entry:
    def __init__(self, key, value, line, pattern=False):
        self.key, self.value, self.line = key, value, line   # value: Dict or list of items
        self.pattern = pattern     # a quoted key: an OpenFOAM regular expression, "(aProps|bProps)"

    def matches(self, name):
        if not self.pattern:
            return self.key == name
        try:
            return re.fullmatch(self.key, name) is not None
        except re.error:
            return False


class Dict:
    """Ordered entries; a value is a Dict or a list of (kind, text, line) tokens and
    nested lists (a `( ... )` or `[ ... ]`)."""

    def __init__(self, entries):
        self.entries = entries

    def get(self, key):
        """the entry of that key; else, as OpenFOAM reads a dictionary, the last quoted
        regular-expression key that matches it (CFDEM's tutorials write
        "(twoWayMPIProps|M2MProps)" { ... })"""
        for e in self.entries:
            if e.key == key and not e.pattern:
                return e
        for e in reversed(self.entries):
            if e.pattern and e.matches(key):
                return e
        return None

    def keys(self):
        return [e.key for e in self.entries]


def _parse_list(toks, i, close, path):
    items = []
    while i < len(toks):
        kind, val, line = toks[i]
        if kind == "punct" and val == close:
            return items, i + 1
        if kind == "punct" and val in "([":
            sub, i = _parse_list(toks, i + 1, ")" if val == "(" else "]", path)
            items.append(sub)
            continue
        if kind == "punct" and val in "{};":
            raise ParseError(f"{path}:{line}: '{val}' inside a list")
        items.append(toks[i])
        i += 1
    raise ParseError(f"{path}: list not closed with '{close}'")


def _parse_dict(toks, i, path, top):
    entries = []
    while i < len(toks):
        kind, key, line = toks[i]
        if kind == "punct" and key == "}":
            if top:
                raise ParseError(f"{path}:{line}: '}}' without '{{'")
            return Dict(entries), i + 1
        if kind == "punct":
            raise ParseError(f"{path}:{line}: keyword expected, found '{key}'")
        if key.startswith("#"):
            raise ParseError(f"{path}:{line}: directive '{key}' is not supported by the import;"
                             " write the included entries into the file")
        i += 1
        pattern = kind == "string"
        if i < len(toks) and toks[i][:2] == ("punct", "{"):
            sub, i = _parse_dict(toks, i + 1, path, False)
            entries.append(Entry(key, sub, line, pattern))
            continue
        value = []
        while True:
            if i >= len(toks):
                raise ParseError(f"{path}:{line}: entry '{key}' not ended by ';'")
            k, v, ln = toks[i]
            if k == "punct" and v == ";":
                i += 1
                break
            if k == "punct" and v in "([":
                sub, i = _parse_list(toks, i + 1, ")" if v == "(" else "]", path)
                value.append(sub)
                continue
            if k == "punct":
                raise ParseError(f"{path}:{ln}: entry '{key}' not ended by ';' (found '{v}')")
            value.append(toks[i])
            i += 1
        entries.append(Entry(key, value, line, pattern))
    if not top:
        raise ParseError(f"{path}: sub-dictionary not closed with '}}'")
    return Dict(entries), i


def read_dict(path):
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except UnicodeDecodeError as e:
        raise ParseError(f"{path}: not a text file (byte {e.start} is not UTF-8)")
    return _parse_dict(tokenize(text, path), 0, path, True)[0]


# ---------------------------------------------------------------- the mapping

class Import:
    def __init__(self, case):
        self.case = case
        self.errors, self.notes = [], []
        self.out = []                      # (key, value) of the new couplingProperties

    def rel(self, path):
        return os.path.relpath(path, os.getcwd()) if not os.path.isabs(self.case) else path

    def error(self, path, e, msg):
        where = f"entry '{e}'" if isinstance(e, str) else f"entry '{e.key}' (line {e.line})"
        self.errors.append(f"{self.rel(path)}: {where}: {msg}")

    def note(self, path, e, msg):
        where = f"entry '{e}'" if isinstance(e, str) else f"entry '{e.key}'"
        self.notes.append(f"{self.rel(path)}: {where}: {msg}")


def words(value):
    """the plain tokens of a value (or of a list value) as strings"""
    if isinstance(value, Dict):
        return None
    flat = value[0] if len(value) == 1 and isinstance(value[0], list) else value
    if any(isinstance(t, list) for t in flat):
        return None
    return [t[1] for t in flat]


def one_word(imp, path, e):
    w = words(e.value)
    if w is None or len(w) != 1 or (len(e.value) == 1 and isinstance(e.value[0], list)):
        imp.error(path, e, "one value expected")
        return None
    return w[0]


def word_list(imp, path, e):
    if isinstance(e.value, Dict) or len(e.value) != 1 or not isinstance(e.value[0], list):
        imp.error(path, e, "a list ( ... ) expected")
        return None
    w = words(e.value)
    if w is None:
        imp.error(path, e, "a list of names expected")
    return w


def refuse_unless_one(imp, path, props, keys, why):
    """an error for each of keys in props whose value is not 1 (a factor this project has not)"""
    for k in keys:
        x = props.get(k)
        if x is None:
            continue
        v = one_word(imp, path, x)
        try:
            unity = abs(float(v) - 1) < 1e-12
        except (TypeError, ValueError):
            unity = False
        if not unity:
            imp.error(path, x, why(k, v))


def boolean(s):
    return {"true": True, "on": True, "yes": True, "1": True,
            "false": False, "off": False, "no": False, "0": False}.get(s)


VOIDAGE_OTHER = {"bigParticle", "GaussVoidFraction", "trilinear", "IBVoidFraction",
                 "dividedSmooth", "weightedNeigbhors", "weightedNeighbors"}
DRAG_OTHER = {"KochHillDrag", "GidaspowDrag", "BeetstraDrag", "SchillerNaumannDrag",
              "RongDrag", "DEMbasedDrag", "ErgunStatFines", "GidaspowDragIB", "ShirgaonkarIB",
              "KochHillRWDrag", "BeetstraDragPoly", "dSauter"}
FORCE_POST = {"volWeightedAverage", "totalMomentumExchange", "particleCellVolume",
              "fieldTimeAverage", "fieldStore", "noDrag", "particleVolume"}
IGNORED_TOP = {   # CFDEM entries with nothing to map: why each is dropped
    "verbose": "CFDEM's extra output; this project's log prints what it checks",
    "syncMode": "no meaning here: LIGGGHTS runs in-process, in step with the gas",
    "checkPeriodicCells": "the gas mesh is used as it is; periodic DEM boundaries are"
                          " handled by the coupling (positions mapped into the box)",
    "useDDTvoidfraction": "the solver always keeps d(eps)/dt in the continuity equation (7)",
    "allowCFDsubTimestep": "the CFD step is always DEM dt x couplingInterval (checked)",
}


def map_props(imp, path, props, name, handled):
    """the keys of <name>Props not in handled: dropped, with one note"""
    e = props.get(name + "Props")
    if e is None or not isinstance(e.value, Dict):
        return None
    rest = [k for k in e.value.keys() if k not in handled]
    if rest:
        imp.note(path, e, "dropped (no equivalent here): " + ", ".join(rest))
    return e.value


def convert(case):
    """(Import, text of the new couplingProperties or None)"""
    imp = Import(case)
    cp = os.path.join(case, "constant", "couplingProperties")
    d = read_dict(cp)
    used = {"FoamFile"}
    if d.get("couplingModel") is not None:
        imp.error(cp, d.get("couplingModel"),
                  "this file is already in this project's format (couplingModel set); nothing to import")
        return imp, None

    # modelType
    mt = "B"
    e = d.get("modelType")
    used.add("modelType")
    if e is None:
        imp.note(cp, "modelType", "missing: model B (this project's default)")
    else:
        v = one_word(imp, cp, e)
        if v == "Bfull":
            imp.note(cp, e, "Bfull becomes B: the particles get Di Felice's eq. (9) as the total"
                     " fluid force, the gas -grad p (no separate pressure-gradient or viscous force)")
            mt = "B"
        elif v in ("A", "B"):
            mt = v
        elif v is not None:
            imp.error(cp, e, f"modelType '{v}' not supported (A, B or Bfull)")

    # couplingInterval
    N = None
    e = d.get("couplingInterval")
    used.add("couplingInterval")
    if e is None:
        imp.error(cp, "couplingInterval", "missing (DEM steps per CFD step)")
    else:
        v = one_word(imp, cp, e)
        if v is not None:
            if re.fullmatch(r"[0-9]+", v) and int(v) >= 1:
                N = int(v)
            else:
                imp.error(cp, e, f"'{v}' is not an integer >= 1")

    # voidFractionModel -> voidage (+ alphaMin of its Props)
    voidage, alphaMin = None, None
    e = d.get("voidFractionModel")
    used.add("voidFractionModel")
    if e is None:
        imp.note(cp, "voidFractionModel", "missing: voidage centre (this project's default)")
    else:
        v = one_word(imp, cp, e)
        if v in ("divided", "centre"):
            voidage = v
            used.add(v + "Props")
            props = map_props(imp, cp, d, v, {"alphaMin", "scaleUpVol", "weight", "porosity",
                                               "interpolation", "verbose"})
            if props is not None:
                a = props.get("alphaMin")
                if a is not None:
                    s = one_word(imp, cp, a)
                    try:
                        alphaMin = float(s)
                        if not 0 < alphaMin < 1:
                            raise ValueError
                    except (TypeError, ValueError):
                        imp.error(cp, a, f"alphaMin in {v}Props must lie in (0, 1), not '{s}'")
                refuse_unless_one(imp, cp, props, ("scaleUpVol", "weight", "porosity"),
                                  lambda k, s: f"{k} {s} in {v}Props not supported: the particle volume is"
                                  " placed as it is (only 1 is accepted)")
                x = props.get("interpolation")
                if x is not None and boolean(one_word(imp, cp, x) or "") is True:
                    imp.note(cp, x, "voidfraction interpolation dropped: a particle sees its cell's eps")
                if props.get("verbose") is not None:
                    pass
        elif v is not None:
            why = ("not supported: the voidage models here are centre (the volume to the centre's cell)"
                   " and divided (29 sub-points of equal volume)")
            if v in VOIDAGE_OTHER:
                why += f"; {v} (particles larger than cells or smoothed voidage) has no equivalent"
            imp.error(cp, e, f"voidFractionModel {v} {why}")

    # dataExchangeModel twoWayMPI + twoWayMPIProps/liggghtsPath -> demScript
    demScript = None
    e = d.get("dataExchangeModel")
    used.add("dataExchangeModel")
    if e is None:
        imp.error(cp, "dataExchangeModel", "missing (twoWayMPI with twoWayMPIProps { liggghtsPath ...; })")
    else:
        v = one_word(imp, cp, e)
        if v == "twoWayMPI":
            used.add("twoWayMPIProps")
            p = d.get("twoWayMPIProps")
            if p is None or not isinstance(p.value, Dict):
                imp.error(cp, "twoWayMPIProps", "missing: it must give liggghtsPath, the DEM script")
            else:
                lp = p.value.get("liggghtsPath")
                if lp is None:
                    imp.error(cp, p, "no liggghtsPath (the DEM script)")
                else:
                    demScript = one_word(imp, cp, lp)
                rest = [k for k in p.value.keys() if k != "liggghtsPath"]
                if rest:
                    imp.note(cp, p, "dropped (no equivalent here): " + ", ".join(rest))
        elif v is not None:
            imp.error(cp, e, f"dataExchangeModel {v} not supported: LIGGGHTS runs inside cfdDemFoam"
                      " and exchanges over MPI (twoWayMPI only; no file, VTK or M2M exchange)")

    # forceModels -> drag DiFelice; other forces mapped to what modelType gives, or refused
    drag = None
    e = d.get("forceModels")
    used.add("forceModels")
    if e is None:
        imp.error(cp, "forceModels", "missing: this project's drag is Di Felice (forceModels ( DiFeliceDrag ))")
    else:
        names = word_list(imp, cp, e) or []
        for f in names:
            if f in ("DiFeliceDrag", "DiFelice"):
                if drag is not None:
                    imp.error(cp, e, f"{f} listed twice")
                drag = "DiFelice"
            elif f in DRAG_OTHER:
                imp.error(cp, e, f"{f} not supported: the only drag here is Di Felice (DiFeliceDrag)")
            elif f == "gradPForce":
                used.add("gradPForceProps")
                if mt == "A":
                    imp.note(cp, e, "gradPForce: model A gives the particles -V_p grad P"
                             " (the gradient of the gas's face pressures); nothing to add")
                else:
                    imp.error(cp, e, "gradPForce with modelType B not supported: model B gives the"
                              " particles Di Felice's eq. (9) as the total fluid force, with no separate"
                              " -V_p grad P; use modelType A (which has it) or drop gradPForce")
            elif f == "Archimedes":
                used.add("ArchimedesProps")
                if mt == "A":
                    imp.note(cp, e, "Archimedes: in model A the buoyancy rho_f g V_p is part of"
                             " -V_p grad P (p holds the hydrostatic part); nothing to add")
                else:
                    imp.error(cp, e, "Archimedes with modelType B not supported: model B gives the"
                              " particles no buoyancy (eq. (9) only); use modelType A, whose -V_p grad P"
                              " holds rho_f g V_p, or drop Archimedes if rho_f/rho_p is negligible")
            elif f == "viscForce":
                used.add("viscForceProps")
                imp.note(cp, e, "viscForce dropped: the particles get no viscous-stress force"
                         " (V_p div tau) in either model")
            elif f in FORCE_POST:
                used.add(f + "Props")
                imp.note(cp, e, f"{f} dropped: a diagnostic of CFDEM's, not a force")
            else:
                imp.error(cp, e, f"force model {f} not supported (forces here: Di Felice drag;"
                          " model A adds -V_p grad P)")
        if drag is None:
            imp.error(cp, e, "no DiFeliceDrag: the drag here is Di Felice's (forceModels ( DiFeliceDrag ))")
    interpolation = None
    if drag:
        used.add("DiFeliceDragProps")
        props = map_props(imp, cp, d, "DiFeliceDrag",
                          {"velFieldName", "voidfractionFieldName", "granVelFieldName", "interpolation",
                           "verbose", "scalarViscosity", "nu", "implForceDEM", "implForceDEMaccumulated",
                           "scale", "scaleDrag", "treatForceDEM", "treatForceExplicit", "voidageFunctionRong",
                           "voidageFunctionTang", "forceSubModels"})
        if props is not None:
            # options that change the force: refused, not dropped (the run would go on with another physics)
            refuse_unless_one(imp, cp, props, ("scale", "scaleDrag"),
                              lambda k, s: f"{k} {s} in DiFeliceDragProps not supported: the drag is Di Felice's"
                              " eq. (9) for the particles as they are (no coarse-graining or scaled drag;"
                              " only 1 is accepted)")
            refused = {"treatForceDEM": "the drag on the particles only, none on the gas; here the gas"
                                        " always gets it back (gasFeedback false is not the same: it also"
                                        " gives the gas eps = 1)",
                       "voidageFunctionRong": "Rong's voidage function; here chi is Di Felice's (eq. 10)",
                       "voidageFunctionTang": "Tang's voidage function; here chi is Di Felice's (eq. 10)"}
            for k, why in refused.items():
                x = props.get(k)
                if x is not None and boolean(one_word(imp, cp, x) or "") is True:
                    imp.error(cp, x, f"{k} true in DiFeliceDragProps not supported: {why}")
            x = props.get("treatForceExplicit")
            if x is not None:
                imp.note(cp, x, "treatForceExplicit: the gas gets Ksl (U - Us) with Ksl U implicit either way;"
                         " the particles' drag is explicit or implicit by the DEM script's fix")
            x = props.get("forceSubModels")
            if x is not None:
                for m in word_list(imp, cp, x) or []:
                    if m != "ImEx":
                        imp.error(cp, x, f"forceSubModels {m} not supported (only ImEx, CFDEM's default,"
                                  " whose switches are read above)")
            for k, want in (("velFieldName", "U"), ("voidfractionFieldName", "voidfraction"),
                            ("granVelFieldName", "Us")):
                x = props.get(k)
                if x is not None and one_word(imp, cp, x) not in (None, want):
                    imp.error(cp, x, f"{k} must be \"{want}\" in DiFeliceDragProps: the solver's"
                              " field names are fixed (U, voidfraction, Us, Ksl, p)")
            x = props.get("interpolation")
            if x is not None and boolean(one_word(imp, cp, x) or "") is True:
                interpolation = "cellPoint"
                imp.note(cp, x, "interpolation true becomes interpolation cellPoint (the gas velocity"
                         " at the particle; eps is still the cell's)")
            for k in ("implForceDEM", "implForceDEMaccumulated"):
                x = props.get(k)
                if x is not None:
                    imp.note(cp, x, f"{k}: explicit or implicit drag in the DEM is chosen by the DEM"
                             " script's fix (couple/cfd/force or couple/cfd/force/implicit)")
            x = props.get("scalarViscosity")
            if x is not None:
                imp.note(cp, x, "scalarViscosity dropped: nu comes from constant/transportProperties")
            if props.get("nu") is not None:
                imp.note(cp, props.get("nu"), "dropped: nu comes from constant/transportProperties")

    # model selectors with nothing to choose here: accepted, dropped with a note, or refused
    def selector(key, accept, other, refuse=False, accept_note=None):
        e = d.get(key)
        used.add(key)
        if e is None:
            return None
        v = one_word(imp, cp, e)
        if v is None:
            return None
        if v in accept:
            if accept_note:
                imp.note(cp, e, f"{v}: {accept_note}")
        elif refuse:
            imp.error(cp, e, f"{v} not supported: {other}")
        else:
            imp.note(cp, e, f"{v}: {other}")
        return v

    v = selector("locateModel", (), "dropped: the particles are located by this project's own"
                 " search (a lattice look-up on blockMesh meshes, else neighbours and the cell tree)")
    if v:
        used.add(v + "Props")
    selector("meshMotionModel", {"noMeshMotion"}, "the gas mesh is static", refuse=True)
    selector("regionModel", {"allRegion"}, "the coupling covers the whole mesh", refuse=True)
    selector("IOModel", (), "dropped: no particle fields are written into the time folders;"
             " particle output comes from the DEM script's dumps")
    selector("probeModel", {"off"}, "dropped: no particle probes")
    selector("averagingModel", {"dense", "dilute"}, "only dense and dilute exist", refuse=True,
             accept_note="dropped: here Us is the Ksl-weighted particle velocity of the cell"
             " and the voidage the particle volume in it (voidage centre or divided)")
    selector("clockModel", (), "dropped: the run ends with a line 'cfdDem timing [s]: ...'")
    selector("smoothingModel", {"off", "noSmoothing"},
             "the exchange fields are not smoothed (only off / noSmoothing)", refuse=True)
    selector("turbulenceModelType", (),
             "dropped: cfdDemFoam solves the laminar volume-averaged equations, no turbulence model")
    e = d.get("solveFlow")
    used.add("solveFlow")
    if e is not None and boolean(one_word(imp, cp, e) or "") is not True:
        imp.error(cp, e, "solveFlow false not supported: the gas is always solved")

    e = d.get("momCoupleModels")
    used.add("momCoupleModels")
    if e is not None:
        for m in word_list(imp, cp, e) or []:
            used.add(m + "Props")
            if m == "implicitCouple":
                continue
            if m == "explicitCouple":
                imp.note(cp, e, "explicitCouple: the gas gets Ksl (U - Us) with Ksl U implicit, the"
                         " same force")
            else:
                imp.error(cp, e, f"momCoupleModels {m} not supported (the gas gets Ksl (U - Us),"
                          " implicitCouple)")

    def commands(path, dd):
        e = dd.get("liggghtsCommandModels")
        if e is None:
            return
        for m in word_list(imp, path, e) or []:
            if m == "runLiggghts":
                continue
            if m == "writeLiggghts":
                imp.note(path, e, "writeLiggghts: each write time already holds <time>/liggghts.restart"
                         " (a checkpoint the run can continue from)")
            else:
                imp.error(path, e, f"liggghtsCommandModels {m} not supported: put the LIGGGHTS"
                          " command into the DEM script")
    used.add("liggghtsCommandModels")
    commands(cp, d)
    lc = os.path.join(case, "constant", "liggghtsCommands")
    if os.path.isfile(lc):
        commands(lc, read_dict(lc))

    for k, why in IGNORED_TOP.items():
        used.add(k)
        if d.get(k) is not None:
            imp.note(cp, d.get(k), "dropped: " + why)

    def is_used(e):
        return any(e.matches(u) for u in used)

    unused_props = [e for e in d.entries if not is_used(e) and isinstance(e.value, Dict)
                    and (e.key.endswith("Props") or (e.pattern and "Props" in e.key))]
    if unused_props:
        imp.note(cp, unused_props[0].key, "sub-dictionaries of models not selected, dropped: "
                 + ", ".join(e.key for e in unused_props))
        used.update(e.key for e in unused_props)
    for e in d.entries:
        if not is_used(e):
            imp.error(cp, e, "not a CFDEMcoupling entry this import knows; remove it or convert it by hand"
                      " (docs/cfdem-migration.md)")

    # the DEM script: couple/cfd couple_every N mpi with N = couplingInterval, a force fix
    if demScript is not None:
        check_script(imp, cp, case, demScript, N)

    # the gas: this solver reads rho from transportProperties (CFDEM: the field 0/rho)
    tp = os.path.join(case, "constant", "transportProperties")
    if os.path.isfile(tp):
        try:
            if read_dict(tp).get("rho") is None:
                imp.error(tp, "rho", "missing: cfdDemFoam reads the fluid density [kg/m3] here"
                          " (CFDEMcoupling takes it from 0/rho); add `rho <value>;`")
        except ParseError as err:
            imp.errors.append(str(err))
    fs = os.path.join(case, "system", "fvSolution")
    if os.path.isfile(fs):
        try:
            if read_dict(fs).get("PIMPLE") is None:
                imp.note(fs, "PIMPLE", "missing: cfdDemFoam reads PIMPLE { nCorrectors ..; } (a PISO"
                         " dictionary is not read); see openfoam-solver/README.md")
            solvers = read_dict(fs).get("solvers")
            if solvers is not None and isinstance(solvers.value, Dict):
                missing = [k for k in ("pFinal", "UFinal") if solvers.value.get(k) is None]
                if missing:
                    imp.note(fs, "solvers", "no " + " and no ".join(missing) + ": PIMPLE's last corrector"
                             " reads them (e.g. `pFinal { $p; relTol 0; }`), or the run stops at its first step")
        except ParseError as err:
            imp.notes.append(str(err))
    # 0/p: fixedFluxPressure wherever p is not fixed; cfdDemFoam refuses CFDEM's usual zeroGradient
    # there (with the gas's weight in its pressure equation, the gas would cross a closed wall)
    p0 = os.path.join(case, "0", "p")
    if os.path.isfile(p0):
        try:
            bf = read_dict(p0).get("boundaryField")
        except ParseError as err:
            bf = None
            imp.notes.append(f"{err} (0/p not checked: it needs fixedFluxPressure where p is not fixed)")
        for e in (bf.value.entries if bf is not None and isinstance(bf.value, Dict) else []):
            t = e.value.get("type") if isinstance(e.value, Dict) else None
            v = words(t.value) if t is not None else None
            if v and v[0] in ("zeroGradient", "fixedGradient"):
                imp.error(p0, e, f"type {v[0]}: cfdDemFoam needs fixedFluxPressure where p is not fixed"
                          " (inlets, walls), so that the gas flux there is the one U gives it; write"
                          " `type fixedFluxPressure; value uniform 0;`")

    if imp.errors:
        return imp, None
    out = [("couplingModel", "liggghts"), ("demScript", f'"{demScript}"'),
           ("couplingInterval", str(N)), ("modelType", mt), ("voidage", voidage or "centre"),
           ("drag", drag)]
    if alphaMin is not None:
        out.append(("alphaMin", repr(alphaMin)))
    if interpolation:
        out.append(("interpolation", interpolation))
    body = ("FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n"
            "    object couplingProperties;\n}\n"
            "// written by `cfddem import-cfdem` from couplingProperties.cfdem (CFDEMcoupling);\n"
            "// the keys: coupling/README.md, the mapping: docs/cfdem-migration.md\n\n")
    body += "".join(f"{k} {v};\n" for k, v in out)
    return imp, body


def script_lines(path):
    """(line number, tokens) of a LIGGGHTS script: '#' comments cut, '&' continuations joined"""
    out, buf, start = [], "", None
    with open(path) as f:
        for n, raw in enumerate(f, 1):
            line = raw.split("#", 1)[0].rstrip()
            if start is None:
                start = n
            if line.endswith("&"):
                buf += line[:-1] + " "
                continue
            buf += line
            if buf.strip():
                out.append((start, buf.split()))
            buf, start = "", None
    return out


def check_script(imp, cp, case, demScript, N):
    path = os.path.normpath(os.path.join(case, demScript))
    if not os.path.isfile(path):
        imp.error(cp, "twoWayMPIProps/liggghtsPath", f"the DEM script {demScript} does not exist"
                  f" (relative to the case: {imp.rel(path)})")
        return
    couple, force, mapArray = [], [], False
    for n, t in script_lines(path):
        if t[0] == "fix" and len(t) >= 4 and t[3] == "couple/cfd":
            couple.append((n, t))
        if t[0] == "fix" and len(t) >= 4 and t[3] in ("couple/cfd/force", "couple/cfd/force/implicit"):
            force.append((n, t))
        if t[0] == "atom_modify" and "map" in t and t[t.index("map") + 1:][:1] == ["array"]:
            mapArray = True
    if not couple:
        imp.error(path, "fix couple/cfd", "missing: the script needs `fix cfd all couple/cfd"
                  f" couple_every {N or 'N'} mpi`")
    for n, t in couple:
        e = Entry("fix " + " ".join(t[1:]), None, n)
        args = t[4:]
        every = args[args.index("couple_every") + 1] if "couple_every" in args[:-1] else None
        if "mpi" not in args:
            imp.error(path, e, "the exchange must be mpi (LIGGGHTS runs in-process)")
        if every is None or not every.isdigit():
            imp.error(path, e, "couple_every must be given as an integer")
        elif N is not None and int(every) != N:
            imp.error(path, e, f"couple_every {every} differs from couplingInterval {N} in"
                      f" {imp.rel(cp)} (they must be equal)")
    if len(couple) > 1:
        imp.error(path, "fix couple/cfd", "more than one couple/cfd fix")
    if not force:
        imp.error(path, "fix couple/cfd/force", "missing: add `fix cfd2 all couple/cfd/force`"
                  " (or couple/cfd/force/implicit)")
    if not mapArray:
        imp.error(path, "atom_modify map array", "missing: the coupling looks particles up by id")


def find_case(arg):
    if os.path.isfile(os.path.join(arg, "constant", "couplingProperties")):
        return arg
    if os.path.isfile(os.path.join(arg, "CFD", "constant", "couplingProperties")):
        return os.path.join(arg, "CFD")            # a CFDEM tutorial folder: CFD/ and DEM/
    return None


def main(argv):
    if any(a in ("-h", "--help") for a in argv):
        print(__doc__.strip())
        return 0
    args = [a for a in argv if a != "--dry-run"]
    dry = len(args) != len(argv)
    unknown = [a for a in args if a.startswith("-")]
    if unknown or len(args) != 1:
        print(f"import-cfdem: error: {'unknown option ' + repr(unknown[0]) if unknown else 'give one case folder'}"
              " (usage: cfddem import-cfdem [--dry-run] <case>; --help for more)", file=sys.stderr)
        return 2
    case = find_case(args[0])
    if case is None:
        print(f"import-cfdem: error: {args[0]}: no constant/couplingProperties (nor CFD/constant/"
              "couplingProperties)", file=sys.stderr)
        return 1
    cp = os.path.join(case, "constant", "couplingProperties")
    if os.path.exists(cp + ".cfdem"):
        print(f"import-cfdem: error: {cp}.cfdem exists (imported before?): remove it to import"
              f" {cp} again", file=sys.stderr)
        return 1
    try:
        imp, body = convert(case)
    except ParseError as err:
        print(f"import-cfdem: error: {err}", file=sys.stderr)
        return 1
    for n in imp.notes:
        print(f"import-cfdem: note: {n}")
    if body is None:
        for e in imp.errors:
            print(f"import-cfdem: error: {e}", file=sys.stderr)
        print(f"import-cfdem: {len(imp.errors)} error(s); nothing written", file=sys.stderr)
        return 1
    if dry:
        print(body, end="")
        return 0
    os.replace(cp, cp + ".cfdem")
    with open(cp, "w") as f:
        f.write(body)
    print(f"import-cfdem: wrote {cp} (the original is {cp}.cfdem):")
    print("".join("    " + l + "\n" for l in body.splitlines() if l and not l.startswith(("//", " ", "{", "}", "Foam"))), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
