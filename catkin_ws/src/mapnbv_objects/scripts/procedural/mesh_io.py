"""Mesh validation (closed, outward-oriented, non-degenerate parts) and OBJ / PLY IO."""

import numpy as np


def connected_components(n_vertices, F):
    """Label per face: connected components through shared vertices, numbered in the
    order of each component's smallest vertex index (so Builder parts keep their order).

    Vectorised min-label propagation with pointer jumping instead of a Python union-find:
    --check on thousands of meshes with up to ~20k faces must stay cheap."""
    F = np.asarray(F, np.int64)
    lab = np.arange(n_vertices)
    src = np.concatenate([F[:, 0], F[:, 1], F[:, 2], F[:, 1], F[:, 2], F[:, 0]])
    dst = np.concatenate([F[:, 1], F[:, 2], F[:, 0], F[:, 0], F[:, 1], F[:, 2]])
    order = np.argsort(dst, kind="stable")
    src, dst = src[order], dst[order]
    starts = np.flatnonzero(np.r_[True, dst[1:] != dst[:-1]])
    targets = dst[starts]
    while True:
        new = lab.copy()
        new[targets] = np.minimum(lab[targets], np.minimum.reduceat(lab[src], starts))
        while True:  # pointer jumping: follow labels to their fixed point
            nxt = new[new]
            if np.array_equal(nxt, new):
                break
            new = nxt
        if np.array_equal(new, lab):
            break
        lab = new
    _, out = np.unique(lab[F[:, 0]], return_inverse=True)
    return out


def check_mesh(V, F, area_eps=1e-12):
    """Validate a mesh made of disjoint closed parts.  Returns a list of error strings
    (empty when valid): indices in range, no repeated index in a face, no (near) zero
    area face, every part (connected component) is closed and consistently oriented
    (each directed edge once, its reverse once) and has positive signed volume."""
    errors = []
    V = np.asarray(V, float)
    F = np.asarray(F, np.int64)
    if F.ndim != 2 or F.shape[1] != 3 or len(F) == 0:
        return ["faces must be a non-empty Mx3 array"]
    if F.min() < 0 or F.max() >= len(V):
        return ["face index out of range"]
    if not np.all(np.isfinite(V)):
        errors.append("non-finite vertex")
    rep = (F[:, 0] == F[:, 1]) | (F[:, 1] == F[:, 2]) | (F[:, 0] == F[:, 2])
    if rep.any():
        errors.append("%d faces with a repeated vertex index" % int(rep.sum()))
    area = 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)
    scale = float((V.max(0) - V.min(0)).max()) or 1.0
    small = area <= area_eps * scale * scale
    if small.any():
        errors.append("%d zero-area faces (min area %.3g)" % (int(small.sum()), float(area.min())))
    lab = connected_components(len(V), F)
    n_parts = int(lab.max()) + 1
    # Parts share no vertices, so all parts can be checked in one pass over the directed
    # edges; the per-part counts below give the same verdict as a per-part loop.
    n = len(V)
    e = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]], 0)
    e_lab = np.tile(lab, 3)
    key = e[:, 0] * n + e[:, 1]
    uniq, inv, cnt = np.unique(key, return_inverse=True, return_counts=True)
    repeated = np.bincount(e_lab, weights=(cnt[inv] != 1) / np.maximum(cnt[inv], 1),
                           minlength=n_parts)
    missing = ~np.isin(e[:, 1] * n + e[:, 0], uniq)
    n_missing = np.bincount(e_lab[missing], minlength=n_parts)
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    vol = np.bincount(lab, weights=(a * np.cross(b, c)).sum(1),
                      minlength=n_parts) / 6.0
    for p in np.flatnonzero((np.rint(repeated) > 0) | (n_missing > 0) | ~(vol > 0)):
        if np.rint(repeated[p]) > 0:
            errors.append("part %d: %d directed edges used more than once (non-manifold or "
                          "inconsistent orientation)" % (p, int(np.rint(repeated[p]))))
        if n_missing[p]:
            errors.append("part %d: open, %d boundary edges" % (p, int(n_missing[p])))
        if not vol[p] > 0:
            errors.append("part %d: signed volume %.3g <= 0 (inward oriented)" % (p, vol[p]))
    return errors


def write_obj(path, V, F, comments=()):
    with open(path, "w") as f:
        for c in comments:
            f.write("# %s\n" % c)
        np.savetxt(f, np.asarray(V), fmt="v %.6f %.6f %.6f")
        np.savetxt(f, np.asarray(F) + 1, fmt="f %d %d %d")


def read_obj(path):
    """Minimal OBJ reader (v / f lines; polygons fan-triangulated)."""
    V, F = [], []
    with open(path) as f:
        for line in f:
            p = line.split()
            if not p:
                continue
            if p[0] == "v":
                V.append([float(x) for x in p[1:4]])
            elif p[0] == "f":
                idx = [int(t.split("/")[0]) for t in p[1:]]
                idx = [i - 1 if i > 0 else len(V) + i for i in idx]
                for k in range(1, len(idx) - 1):
                    F.append([idx[0], idx[k], idx[k + 1]])
    return np.array(V, float).reshape(-1, 3), np.array(F, np.int64).reshape(-1, 3)


def write_ply(path, V, F, comments=()):
    V, F = np.asarray(V), np.asarray(F)
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\n")
        for c in comments:
            f.write("comment %s\n" % c)
        f.write("element vertex %d\nproperty float x\nproperty float y\nproperty float z\n" % len(V))
        f.write("element face %d\nproperty list uchar int vertex_indices\nend_header\n" % len(F))
        np.savetxt(f, V, fmt="%.6f %.6f %.6f")
        np.savetxt(f, F, fmt="3 %d %d %d")

