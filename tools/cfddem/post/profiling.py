"""OpenFOAM's profiling output: <time>/uniform/profiling (in each processorN/ of a parallel
run), written when system/controlDict has `profiling { active true; }`.

Each trigger is a sub-dictionary of `profiling` with its id, parentId, description, calls
and totalTime [s] on that rank; the solver's own triggers are named in cfdDemFoam.C.
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))  # tools/
from cfddem.case import foamdict  # noqa: E402


def triggers(path):
    """{description: (calls, total s, the parent trigger's description or None)} of a
    profiling file; foamdict.DictError if it cannot be read or has no `profiling`"""
    entries = foamdict.read(path)
    if "profiling" not in entries or not isinstance(entries["profiling"].value, dict):
        raise foamdict.DictError(f"{path}: no 'profiling' dictionary (is profiling active?)")
    rows = {}
    for e in entries["profiling"].value.values():
        t = {k: v.value[0] for k, v in e.value.items()}
        rows[int(t["id"])] = (t["description"].strip('"'), int(t["calls"]), float(t["totalTime"]),
                              int(t.get("parentId", -1)))
    return {d: (calls, total, rows[parent][0] if parent in rows else None)
            for d, calls, total, parent in rows.values()}
