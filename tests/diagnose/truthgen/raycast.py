"""True range to the first surface of a sistr-scene/1 scene (recording-format.md section 4).

Surfaces: the floor, an infinite plane z = floor_z; axis-aligned boxes; vertical cylinders
(side and both caps); wires, capsules between a and b; foliage, a volume that a beam crossing
it hits at a Poisson process of rate hit_per_m along the beam. Each function returns the
distance t (n,) along rays of origins O (n, 3) and unit directions D (n, 3), inf where nothing
is hit.
"""
import numpy as np

_EPS = 1e-9


def _safe_inverse(d):
    tiny = np.where(d >= 0.0, 1e-300, -1e-300)
    return 1.0 / np.where(np.abs(d) < 1e-300, tiny, d)


class Rays:
    """Origins and unit directions, with per-axis columns and inverse directions computed once
    for all the slab tests."""

    def __init__(self, O, D):
        self.O, self.D = O, D
        self.o = [np.ascontiguousarray(O[:, k]) for k in range(3)]
        self.inv = [_safe_inverse(np.ascontiguousarray(D[:, k])) for k in range(3)]


def _slab(rays, lo, hi):
    """Entry and exit distances of the ray through the box [lo, hi]."""
    t_near = t_far = None
    for k in range(3):
        t_a = (lo[k] - rays.o[k]) * rays.inv[k]
        t_b = (hi[k] - rays.o[k]) * rays.inv[k]
        near, far = np.minimum(t_a, t_b), np.maximum(t_a, t_b)
        t_near = near if t_near is None else np.maximum(t_near, near)
        t_far = far if t_far is None else np.minimum(t_far, far)
    return t_near, t_far


def floor_hit(O, D, floor_z):
    going_down = D[:, 2] < -_EPS
    t = np.full(len(O), np.inf)
    t[going_down] = (floor_z - O[going_down, 2]) / D[going_down, 2]
    t[t <= _EPS] = np.inf
    return t


def box_hit(rays, lo, hi):
    t_near, t_far = _slab(rays, lo, hi)
    hit = (t_far >= t_near) & (t_near > _EPS)
    return np.where(hit, t_near, np.inf)


def cylinder_hit(O, D, base, radius, height):
    bx, by, bz = base
    ox, oy = O[:, 0] - bx, O[:, 1] - by
    dx, dy = D[:, 0], D[:, 1]
    a = dx * dx + dy * dy
    b = 2.0 * (ox * dx + oy * dy)
    c = ox * ox + oy * oy - radius * radius
    disc = b * b - 4.0 * a * c
    t = np.full(len(O), np.inf)
    side = (disc >= 0.0) & (a > _EPS)
    with np.errstate(invalid="ignore", divide="ignore"):
        root = np.sqrt(np.where(side, disc, 0.0))
        for t_side in ((-b - root) / (2.0 * a), (-b + root) / (2.0 * a)):
            z = O[:, 2] + t_side * D[:, 2]
            ok = side & (t_side > _EPS) & (z >= bz) & (z <= bz + height)
            t = np.where(ok & (t_side < t), t_side, t)
        for z_cap in (bz, bz + height):
            t_cap = (z_cap - O[:, 2]) / np.where(np.abs(D[:, 2]) < _EPS, np.nan, D[:, 2])
            px, py = ox + t_cap * dx, oy + t_cap * dy
            ok = (t_cap > _EPS) & (px * px + py * py <= radius * radius)
            t = np.where(ok & (t_cap < t), t_cap, t)
    return t


def capsule_hit(O, D, a, b, radius):
    """Capsule = the points within radius of segment ab: a cylinder body and two spheres."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    ba = b - a
    oa = O - a
    baba = ba @ ba
    bard = D @ ba
    baoa = oa @ ba
    rdoa = np.einsum("ij,ij->i", D, oa)
    oaoa = np.einsum("ij,ij->i", oa, oa)
    qa = baba - bard * bard
    qb = baba * rdoa - baoa * bard
    qc = baba * oaoa - baoa * baoa - radius * radius * baba
    h = qb * qb - qa * qc
    t = np.full(len(O), np.inf)
    with np.errstate(invalid="ignore", divide="ignore"):
        t_body = (-qb - np.sqrt(np.maximum(h, 0.0))) / qa
        along = baoa + t_body * bard
        body = (h >= 0.0) & (qa > _EPS) & (along > 0.0) & (along < baba) & (t_body > _EPS)
        t = np.where(body, t_body, t)
        for end in (a, b):
            oc = O - end
            sb = np.einsum("ij,ij->i", D, oc)
            sc = np.einsum("ij,ij->i", oc, oc) - radius * radius
            sh = sb * sb - sc
            t_sphere = -sb - np.sqrt(np.maximum(sh, 0.0))
            ok = (sh >= 0.0) & (t_sphere > _EPS) & ~body
            t = np.where(ok & (t_sphere < t), t_sphere, t)
    return t


def foliage_hit(rays, lo, hi, hit_per_m, u):
    """First event of a Poisson process of rate hit_per_m along the beam inside the volume;
    u (n,) are uniform draws in (0, 1], one per beam, so the first event is at
    t_entry - ln(u) / hit_per_m."""
    t_near, t_far = _slab(rays, lo, hi)
    t_in = np.maximum(t_near, 0.0)
    t_event = t_in - np.log(u) / hit_per_m
    hit = (t_far > t_in) & (t_event < t_far)
    return np.where(hit, t_event, np.inf)


def first_hit(scene, O, D, foliage_u):
    """Distance to the first surface along each ray and that surface's index (0 the floor, then
    boxes, cylinders, wires, foliage in scene order; -1 for none). foliage_u (n, n_foliage)."""
    rays = Rays(O, D)
    t = floor_hit(O, D, scene.get("floor_z", 0.0))
    surface = np.where(np.isfinite(t), 0, -1)
    candidates = []
    for box in scene.get("boxes", []):
        candidates.append(lambda b=box: box_hit(rays, b["min"], b["max"]))
    for cyl in scene.get("cylinders", []):
        candidates.append(lambda c=cyl: cylinder_hit(O, D, c["base"], c["radius"], c["height"]))
    for wire in scene.get("wires", []):
        candidates.append(lambda w=wire: capsule_hit(O, D, w["a"], w["b"], w["radius"]))
    for k, leaf in enumerate(scene.get("foliage", [])):
        candidates.append(lambda f=leaf, k=k: foliage_hit(rays, f["min"], f["max"],
                                                          f["hit_per_m"], foliage_u[:, k]))
    for index, cast in enumerate(candidates, start=1):
        t_surface = cast()
        nearer = t_surface < t
        t = np.where(nearer, t_surface, t)
        surface = np.where(nearer, index, surface)
    return t, surface
