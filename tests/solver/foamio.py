"""Minimal reader for OpenFOAM ASCII fields and polyMesh (the test cases' output).

Only what the solver tests need: internalField (uniform or nonuniform), patch
values of surface fields, cell centres (computed from points/faces/owner/neighbour),
and the face->cell addressing.
"""
import os
import re
import sys
import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from cfddem.case.foamdict import time_folders  # noqa: E402


def _strip(text):
    text = re.sub(r'/\*.*?\*/', '', text, flags=re.S)
    return re.sub(r'//[^\n]*', '', text)


def _read_list(text, pos, vector):
    """Parse `N ( ... )` starting at pos; returns (array, end position)."""
    m = re.compile(r'\s*(\d+)\s*\(').match(text, pos)
    n = int(m.group(1))
    start = m.end()
    depth, i = 1, start
    while depth:
        c = text[i]
        if c == '(':
            depth += 1
        elif c == ')':
            depth -= 1
        i += 1
    body = text[start:i - 1]
    if vector:
        vals = np.array([[float(x) for x in v.split()]
                         for v in re.findall(r'\(([^()]*)\)', body)])
        vals = vals.reshape(n, -1) if n else np.zeros((0, 3))
    else:
        vals = np.array([float(x) for x in body.split()])
    assert len(vals) == n, (len(vals), n)
    return vals, i


def _value(text, key_pos, vector, n):
    """Value after `key` at key_pos: uniform X or nonuniform List<..> N (...)."""
    m = re.compile(r'\s*(uniform|nonuniform)\s*').match(text, key_pos)
    kind, p = m.group(1), m.end()
    if kind == 'uniform':
        if vector:
            mv = re.compile(r'\(([^()]*)\)').match(text, p)
            v = np.array([float(x) for x in mv.group(1).split()])
            return np.tile(v, (n, 1))
        mv = re.compile(r'([-+0-9.eE]+)').match(text, p)
        return np.full(n, float(mv.group(1)))
    p = re.compile(r'List<\w+>').match(text, p).end()
    vals, _ = _read_list(text, p, vector)
    return vals


class Mesh:
    def __init__(self, case):
        d = os.path.join(case, 'constant', 'polyMesh')
        self.points = self._file_list(os.path.join(d, 'points'), True)
        faces_txt = _strip(open(os.path.join(d, 'faces')).read())
        body = faces_txt[faces_txt.index('}') + 1:]
        m = re.search(r'(\d+)\s*\(', body)
        self.faces = [list(map(int, f.split()))
                      for f in re.findall(r'\d+\s*\(([^()]*)\)', body[m.end():])]
        self.owner = self._file_list(os.path.join(d, 'owner'), False).astype(int)
        self.neighbour = self._file_list(os.path.join(d, 'neighbour'), False).astype(int)
        self.nInternal = len(self.neighbour)
        self.nCells = int(max(self.owner.max(), self.neighbour.max())) + 1
        self.patches = self._boundary(os.path.join(d, 'boundary'))
        self._geometry()

    @staticmethod
    def _file_list(path, vector):
        t = _strip(open(path).read())
        t = t[t.index('}') + 1:]
        m = re.search(r'\d+\s*\(', t)
        vals, _ = _read_list(t, m.start(), vector)
        return vals

    @staticmethod
    def _boundary(path):
        t = _strip(open(path).read())
        t = t[t.index('}') + 1:]
        out = {}
        for name, body in re.findall(r'(\w+)\s*\{([^{}]*)\}', t):
            nf = int(re.search(r'nFaces\s+(\d+)', body).group(1))
            sf = int(re.search(r'startFace\s+(\d+)', body).group(1))
            out[name] = (sf, nf)
        return out

    def _geometry(self):
        nF = len(self.faces)
        self.Cf = np.zeros((nF, 3))
        self.Sf = np.zeros((nF, 3))
        for i, f in enumerate(self.faces):
            p = self.points[f]
            c = p.mean(axis=0)
            s = np.zeros(3)
            for k in range(len(f)):
                s += 0.5 * np.cross(p[k] - c, p[(k + 1) % len(f)] - c)
            self.Cf[i], self.Sf[i] = c, s
        # cell volume and centre from the divergence theorem (pyramids on faces)
        approx = np.zeros((self.nCells, 3))
        cnt = np.zeros(self.nCells)
        for arr, idx in ((self.owner, slice(None)), (self.neighbour, slice(0, self.nInternal))):
            np.add.at(approx, arr, self.Cf[idx])
            np.add.at(cnt, arr, 1)
        approx /= cnt[:, None]
        V = np.zeros(self.nCells)
        C = np.zeros((self.nCells, 3))
        for cells, sign, idx in ((self.owner, 1.0, slice(None)),
                                 (self.neighbour, -1.0, slice(0, self.nInternal))):
            pv = sign * np.einsum('ij,ij->i', self.Sf[idx], self.Cf[idx] - approx[cells]) / 3.0
            np.add.at(V, cells, pv)
            np.add.at(C, cells, pv[:, None] * (0.75 * self.Cf[idx] + 0.25 * approx[cells]))
        self.V = V
        self.C = C / V[:, None]


def read_field(case, time, name, n=None, patch=None):
    """internalField of a vol/surface field, or the values on `patch`."""
    path = os.path.join(case, time, name)
    t = _strip(open(path).read())
    vector = 'Vector' in re.search(r'class\s+(\w+)', t).group(1)
    if patch is None:
        pos = re.search(r'internalField', t).end()
        return _value(t, pos, vector, n or 1)
    b = t[re.search(r'boundaryField', t).end():]
    m = re.search(r'\b' + patch + r'\b\s*\{', b)
    sub = b[m.end():]
    pos = re.search(r'\bvalue\b', sub).end()
    return _value(sub, pos, vector, n or 1)


def times(case):
    """the case's time folders, in time order"""
    return time_folders(case)
