"""Shard dataset for the completion network, and a tiny synthetic generator for smoke tests.

Shard layout (written by the data generator):
  DIR/<split>_<NNN>_partial.npy  float32 (or float16) [S, N, 3]   partial cloud, normalised
  DIR/<split>_<NNN>_gt.npy       float32 (or float16) [S, M, 3]   complete cloud, same frame
  DIR/<split>_<NNN>_meta.csv     one row per sample (columns include sample index, object id, class)
Both clouds are normalised with the partial's bounding-box centre and max radius (partial max
norm = 1); objects are gravity aligned (z up).
"""

import csv
import glob
import math
import os
import re
from typing import Dict, List, Optional

import numpy as np

_SHARD_RE = re.compile(r"^(?P<split>[A-Za-z0-9]+)_(?P<num>\d+)_partial\.npy$")


def _find_col(fieldnames, candidates):
    low = {f.strip().lower(): f for f in fieldnames}
    for c in candidates:
        if c in low:
            return low[c]
    for c in candidates:  # substring match as a fallback
        for k, f in low.items():
            if c in k:
                return f
    return None


class ShardDataset:
    """All shards of one split, memory-mapped; samples addressed by a global index. `data_dir`
    may name several folders, comma-separated (e.g. procedural and FlightGear data made apart)."""

    def __init__(self, data_dir: str, split: str):
        self.data_dir, self.split = data_dir, split
        files = []
        for d in [x for x in data_dir.split(",") if x]:
            found = []
            for p in glob.glob(os.path.join(d, "%s_*_partial.npy" % split)):
                m = _SHARD_RE.match(os.path.basename(p))
                if m and m.group("split") == split:
                    found.append((int(m.group("num")), p))
            files += [p for _, p in sorted(found)]
        files = list(enumerate(files))
        if not files:
            raise FileNotFoundError("no shards %s/%s_NNN_partial.npy" % (data_dir, split))
        self.partial, self.gt, self.meta = [], [], []
        for _, p in files:
            g = p[: -len("_partial.npy")] + "_gt.npy"
            a = np.load(p, mmap_mode="r")
            b = np.load(g, mmap_mode="r")
            if a.ndim != 3 or a.shape[2] != 3 or b.ndim != 3 or b.shape[2] != 3 or a.shape[0] != b.shape[0]:
                raise ValueError("bad shard shapes %s %s / %s %s" % (p, a.shape, g, b.shape))
            self.partial.append(a)
            self.gt.append(b)
            self.meta.append(self._read_meta(p[: -len("_partial.npy")] + "_meta.csv", a.shape[0]))
        sizes = np.array([a.shape[0] for a in self.partial], dtype=np.int64)
        self.offsets = np.concatenate([[0], np.cumsum(sizes)])
        self.n = int(self.offsets[-1])
        self.num_partial_points = int(self.partial[0].shape[1])
        self.num_gt_points = int(self.gt[0].shape[1])

    @staticmethod
    def _read_meta(path: str, rows: int) -> List[Dict[str, str]]:
        if not os.path.exists(path):
            return [{"class": "unknown", "object_id": ""} for _ in range(rows)]
        with open(path, newline="") as f:
            rd = csv.DictReader(f)
            fields = rd.fieldnames or []
            ccls = _find_col(fields, ["class", "class_name", "category", "label"])
            cobj = _find_col(fields, ["object_id", "object", "obj_id", "mesh"])
            out = []
            for r in rd:
                out.append({"class": (r.get(ccls) or "unknown") if ccls else "unknown",
                            "object_id": (r.get(cobj) or "") if cobj else "", **r})
        if len(out) != rows:
            raise ValueError("%s has %d rows, shard has %d samples" % (path, len(out), rows))
        return out

    def __len__(self):
        return self.n

    def _locate(self, i: int):
        s = int(np.searchsorted(self.offsets, i, side="right") - 1)
        return s, int(i - self.offsets[s])

    def meta_of(self, i: int) -> Dict[str, str]:
        s, r = self._locate(i)
        return self.meta[s][r]

    def get(self, idx, num_points: int, rng: Optional[np.random.Generator] = None):
        """Stack samples idx -> (partial [B, num_points, 3], gt [B, M, 3]) float32.

        If the shards' N differs from num_points the partial is resampled (without replacement when
        possible) with rng (or a fixed per-index generator when rng is None)."""
        parts, gts = [], []
        for i in idx:
            s, r = self._locate(int(i))
            p = np.asarray(self.partial[s][r], dtype=np.float32)
            if p.shape[0] != num_points:
                g = rng if rng is not None else np.random.default_rng(int(i))
                sel = g.choice(p.shape[0], num_points, replace=p.shape[0] < num_points)
                p = p[sel]
            parts.append(p)
            gts.append(np.asarray(self.gt[s][r], dtype=np.float32))
        return np.stack(parts, 0), np.stack(gts, 0)


def yaw_matrices(angles: np.ndarray) -> np.ndarray:
    """[B] -> [B, 3, 3] rotations about z (applied as p @ R^T)."""
    c, s = np.cos(angles), np.sin(angles)
    R = np.zeros((len(angles), 3, 3), dtype=np.float32)
    R[:, 0, 0], R[:, 0, 1], R[:, 1, 0], R[:, 1, 1], R[:, 2, 2] = c, -s, s, c, 1.0
    return R


# ------------------------------------------------------------------ synthetic data (smoke tests)
def _sample_box(rng, n, size):
    sx, sy, sz = size
    areas = np.array([sy * sz, sy * sz, sx * sz, sx * sz, sx * sy, sx * sy])
    face = rng.choice(6, n, p=areas / areas.sum())
    u, v = rng.uniform(-0.5, 0.5, n), rng.uniform(-0.5, 0.5, n)
    p = np.zeros((n, 3))
    for f in range(6):
        m = face == f
        ax = f // 2
        sign = 0.5 if f % 2 == 0 else -0.5
        o = [a for a in range(3) if a != ax]
        p[m, ax] = sign
        p[m, o[0]] = u[m]
        p[m, o[1]] = v[m]
    return p * np.array(size)


def _sample_cylinder(rng, n, r, h):
    side = 2 * math.pi * r * h
    cap = math.pi * r * r
    kind = rng.choice(3, n, p=np.array([side, cap, cap]) / (side + 2 * cap))
    t = rng.uniform(0, 2 * math.pi, n)
    p = np.zeros((n, 3))
    m = kind == 0
    p[m, 0], p[m, 1], p[m, 2] = r * np.cos(t[m]), r * np.sin(t[m]), rng.uniform(-h / 2, h / 2, m.sum())
    for k, z in ((1, h / 2), (2, -h / 2)):
        m = kind == k
        rr = r * np.sqrt(rng.uniform(0, 1, m.sum()))
        p[m, 0], p[m, 1], p[m, 2] = rr * np.cos(t[m]), rr * np.sin(t[m]), z
    return p


def synthetic_sample(rng, n_partial=2048, n_gt=2048):
    """A random box or cylinder; the partial keeps the points on one side of a random vertical
    plane near the centre (a 'half cut away'), both normalised with the partial's bbox centre and
    max radius."""
    cls = "box" if rng.uniform() < 0.5 else "cylinder"
    dense = 8 * max(n_partial, n_gt)
    if cls == "box":
        pts = _sample_box(rng, dense, rng.uniform(0.3, 1.0, 3))
    else:
        pts = _sample_cylinder(rng, dense, rng.uniform(0.15, 0.5), rng.uniform(0.3, 1.0))
    a = rng.uniform(0, 2 * math.pi)
    nrm = np.array([math.cos(a), math.sin(a), 0.0])
    keep = pts @ nrm > rng.uniform(-0.1, 0.1)
    part = pts[keep]
    part = part[rng.choice(len(part), n_partial, replace=len(part) < n_partial)]
    gt = pts[rng.choice(len(pts), n_gt, replace=False)]
    c = 0.5 * (part.min(0) + part.max(0))
    s = np.linalg.norm(part - c, axis=1).max()
    return ((part - c) / s).astype(np.float32), ((gt - c) / s).astype(np.float32), cls


def write_synthetic_shards(out_dir, n_train=48, n_val=16, seed=0, n_partial=2048, n_gt=2048, shard_size=32):
    os.makedirs(out_dir, exist_ok=True)
    rng = np.random.default_rng(seed)
    for split, n in (("train", n_train), ("val", n_val)):
        for si, start in enumerate(range(0, n, shard_size)):
            rows = min(shard_size, n - start)
            P, G, meta = [], [], []
            for r in range(rows):
                p, g, cls = synthetic_sample(rng, n_partial, n_gt)
                P.append(p)
                G.append(g)
                meta.append((start + r, "%s_%04d" % (cls, start + r), cls))
            base = os.path.join(out_dir, "%s_%03d" % (split, si))
            np.save(base + "_partial.npy", np.stack(P))
            np.save(base + "_gt.npy", np.stack(G))
            with open(base + "_meta.csv", "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["sample_index", "object_id", "class"])
                w.writerows(meta)
