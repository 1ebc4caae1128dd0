"""Reader for LIGGGHTS `dump custom` text files (one or more snapshots per file)."""
import glob
import os
import re
import numpy as np


def gas_start_step(inputs):
    """the DEM step at which a run's gas starts (its gas clock's t = 0), from the run's
    inputs.json (written by the case's Allrun): the settling's steps, settleTime /
    settleTimeStep (the settling may run at another step than the coupled run)"""
    return round(float(inputs["settleTime"]) / float(inputs.get("settleTimeStep", inputs["demTimeStep"])))


class TruncatedDump(ValueError):
    """The file ends inside a snapshot (still being written, or the run was killed)."""
    def __init__(self, path, complete):
        ValueError.__init__(self, "%s: the last snapshot is incomplete (%d complete ones read)"
                            % (path, len(complete)))
        self.complete = complete


class Snapshot:
    def __init__(self, step, box, columns, data):
        self.step = step
        self.box = box                    # (3, 2) lower/upper bounds
        self.columns = columns
        self.data = data                  # (N, ncol) float array

    def __len__(self):
        return self.data.shape[0]

    def col(self, name):
        try:
            return self.data[:, self.columns.index(name)]
        except ValueError:
            raise KeyError("dump has no column '%s' (columns: %s)" % (name, " ".join(self.columns)))

    def xyz(self):
        return np.column_stack([self.col("x"), self.col("y"), self.col("z")])

    def vel(self):
        return np.column_stack([self.col("vx"), self.col("vy"), self.col("vz")])


def read_dump(path):
    """All snapshots in one dump file, as a list of Snapshot."""
    snaps = []
    with open(path) as f:
        lines = f.read().split("\n")
    i = 0
    while i < len(lines):
        if not lines[i].startswith("ITEM: TIMESTEP"):
            i += 1
            continue
        try:
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            box = np.array([[float(v) for v in lines[i + 5 + k].split()[:2]] for k in range(3)])
            header = lines[i + 8]
            if not header.startswith("ITEM: ATOMS"):
                raise ValueError("expected 'ITEM: ATOMS', got '%s'" % header)
            columns = header.split()[2:]
            rows = lines[i + 9:i + 9 + n]
            if len(rows) < n or (n and not rows[-1].strip()):
                raise TruncatedDump(path, snaps)
            data = np.array([r.split() for r in rows], dtype=float).reshape(n, len(columns))
        except TruncatedDump:
            raise
        except IndexError:
            raise TruncatedDump(path, snaps)
        except ValueError as e:
            raise ValueError("%s: malformed dump near line %d: %s" % (path, i + 1, e))
        snaps.append(Snapshot(step, box, columns, data))
        i += 9 + n
    return snaps


def dump_files(pattern):
    """Dump files matching a glob, sorted by the step number in their names."""
    def step_of(p):
        m = re.findall(r"(\d+)", os.path.basename(p))
        return int(m[-1]) if m else -1
    return sorted(glob.glob(pattern), key=step_of)
