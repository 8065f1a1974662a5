"""The angle between a beam and the normal of the surface it hits (spec 6.1's incidence_deg).

Only the held-out set's incidence-dependent range error needs it; the check of the recordings
uses it to see that error. Normals per surface kind of raycast.first_hit: the floor +z; a box
the outward normal of the face the hit lies on; a vertical cylinder radial on its side, +-z on
its caps; a wire's capsule from the nearest point of its axis. Foliage has no surface: 0 deg.
"""
import numpy as np

_FACE_EPS = 1e-6


def _box_normal(p, lo, hi):
    """Outward normal of the face of [lo, hi] nearest each point p (n, 3)."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    gaps = np.concatenate([np.abs(p - lo), np.abs(p - hi)], axis=1)  # (n, 6)
    face = np.argmin(gaps, axis=1)
    n = np.zeros_like(p)
    n[np.arange(len(p)), face % 3] = np.where(face < 3, -1.0, 1.0)
    return n


def _cylinder_normal(p, base, radius, height):
    bx, by, bz = base
    n = np.zeros_like(p)
    n[:, 0], n[:, 1] = p[:, 0] - bx, p[:, 1] - by
    n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)
    bottom = np.abs(p[:, 2] - bz) < _FACE_EPS
    top = np.abs(p[:, 2] - (bz + height)) < _FACE_EPS
    n[bottom] = (0.0, 0.0, -1.0)
    n[top] = (0.0, 0.0, 1.0)
    return n


def _capsule_normal(p, a, b):
    a, b = np.asarray(a, float), np.asarray(b, float)
    ab = b - a
    s = np.clip((p - a) @ ab / (ab @ ab), 0.0, 1.0)
    n = p - (a + s[:, None] * ab)
    return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)


def normals(scene, points, surface):
    """Unit normals (n, 3) at hit points (n, 3) of the surfaces indexed as raycast.first_hit
    does; zero where nothing was hit or the surface is foliage."""
    n = np.zeros_like(points)
    n[surface == 0] = (0.0, 0.0, 1.0)
    shapes = ([("box", b) for b in scene.get("boxes", [])]
              + [("cyl", c) for c in scene.get("cylinders", [])]
              + [("wire", w) for w in scene.get("wires", [])])
    for index, (kind, shape) in enumerate(shapes, start=1):
        on = surface == index
        if not on.any():
            continue
        p = points[on]
        if kind == "box":
            n[on] = _box_normal(p, shape["min"], shape["max"])
        elif kind == "cyl":
            n[on] = _cylinder_normal(p, shape["base"], shape["radius"], shape["height"])
        else:
            n[on] = _capsule_normal(p, shape["a"], shape["b"])
    return n


def incidence_deg(scene, O, D, t, surface):
    """Incidence angle (deg, 0 = head-on) of rays O + t D (n, 3) on the surfaces they hit;
    0 where the ray hits nothing or foliage."""
    hit = np.isfinite(t)
    points = O + np.where(hit, t, 0.0)[:, None] * D
    n = normals(scene, points, np.where(hit, surface, -1))
    cos = np.abs(np.einsum("ij,ij->i", n, D))
    has_normal = np.linalg.norm(n, axis=1) > 0.5
    return np.where(hit & has_normal, np.degrees(np.arccos(np.clip(cos, 0.0, 1.0))), 0.0)
