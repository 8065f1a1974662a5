"""The scenes of the catalogue (sistr-scene/1), inside the SISTR enclosure 5.79 x 5.49 x 6.10 m.

urban, urban_b and posts are looked at from above (a downward scanner at about 2 m, like the
urban mock-up); board is the characterisation (a white board 3 m in front of a level scanner);
room surrounds a level scanner with walls, a pillar and crates, so that its beams see ranges
from 1 to 5 m. Below them, the held-out set's variations (jittered layouts, a new one).
"""
import numpy as np


def _box(lo, hi, material):
    return {"min": list(lo), "max": list(hi), "material": material}


def _post(x, y, radius, height, material="steel"):
    return {"base": [x, y, 0.0], "radius": radius, "height": height, "material": material}


URBAN = {
    "format": "sistr-scene/1",
    "floor_z": 0.0,
    "boxes": [
        _box((0.90, 0.80, 0.0), (1.60, 2.00, 0.75), "plywood"),
        _box((2.30, 3.00, 0.0), (3.40, 4.20, 1.10), "brick"),
        _box((3.90, 0.70, 0.0), (4.50, 1.30, 0.30), "cinder_block"),
        _box((2.60, 1.50, 0.0), (3.10, 2.10, 0.45), "cinder_block"),
        _box((1.00, 3.70, 0.0), (1.90, 4.70, 0.40), "plywood"),
        _box((4.30, 2.60, 0.0), (5.00, 3.40, 0.60), "plywood"),
    ],
    "cylinders": [
        _post(4.70, 4.30, 0.06, 1.60),
        _post(1.90, 2.60, 0.12, 1.20, "concrete"),
        _post(3.60, 0.40, 0.05, 1.40),
    ],
    "wires": [{"a": [0.30, 2.90, 1.50], "b": [5.50, 2.90, 1.50], "radius": 0.004}],
}

URBAN_B = {
    "format": "sistr-scene/1",
    "floor_z": 0.0,
    "boxes": [
        _box((0.60, 3.20, 0.0), (1.50, 4.40, 0.90), "brick"),
        _box((1.80, 0.60, 0.0), (2.90, 1.40, 0.55), "plywood"),
        _box((3.20, 2.20, 0.0), (4.10, 3.10, 0.35), "cinder_block"),
        _box((3.40, 2.40, 0.35), (3.90, 2.90, 0.80), "cinder_block"),
        _box((4.60, 0.50, 0.0), (5.30, 1.60, 1.00), "plywood"),
        _box((2.00, 4.30, 0.0), (2.40, 5.00, 0.25), "plywood"),
    ],
    "cylinders": [
        _post(2.50, 2.60, 0.08, 1.50),
        _post(5.00, 3.80, 0.10, 0.90, "concrete"),
    ],
    "wires": [{"a": [1.00, 0.30, 1.30], "b": [1.00, 5.20, 1.30], "radius": 0.003}],
    "foliage": [{"min": [3.90, 3.70, 0.0], "max": [4.80, 4.80, 1.30], "hit_per_m": 3.0}],
}

POSTS = {
    "format": "sistr-scene/1",
    "floor_z": 0.0,
    "boxes": [
        _box((2.00, 2.00, 0.0), (3.00, 3.00, 0.25), "plywood"),
        _box((4.60, 4.20, 0.0), (5.40, 5.00, 0.70), "brick"),
    ],
    "cylinders": [
        _post(1.00, 1.00, 0.05, 1.70),
        _post(1.00, 2.50, 0.10, 0.90, "concrete"),
        _post(1.00, 4.00, 0.15, 0.60, "concrete"),
        _post(2.50, 1.00, 0.08, 1.30),
        _post(2.50, 4.00, 0.05, 1.50),
        _post(4.00, 1.00, 0.12, 1.10, "concrete"),
        _post(4.00, 2.50, 0.06, 1.65),
        _post(4.00, 4.00, 0.10, 0.80, "concrete"),
    ],
    "wires": [{"a": [0.40, 1.75, 1.10], "b": [5.40, 3.25, 1.10], "radius": 0.005}],
}

BOARD = {
    "format": "sistr-scene/1",
    "floor_z": 0.0,
    "boxes": [_box((4.50, 2.185, 0.50), (4.52, 3.215, 1.50), "white_paper")],
}

ROOM = {
    "format": "sistr-scene/1",
    "floor_z": 0.0,
    "boxes": [
        _box((5.60, 0.00, 0.0), (5.79, 5.49, 2.50), "concrete"),
        _box((0.00, 0.00, 0.0), (5.79, 0.15, 2.50), "concrete"),
        _box((0.00, 5.34, 0.0), (5.79, 5.49, 2.50), "concrete"),
        _box((0.00, 0.15, 0.0), (0.15, 5.34, 2.50), "concrete"),
        _box((3.90, 2.00, 0.40), (3.92, 3.00, 1.60), "white_paper"),
        _box((4.20, 3.80, 0.0), (4.90, 4.60, 1.20), "plywood"),
        _box((1.00, 4.10, 0.0), (1.60, 4.80, 1.30), "plywood"),
    ],
    "cylinders": [_post(2.00, 1.20, 0.15, 2.40, "concrete")],
}

SCENES = {"urban": URBAN, "urban_b": URBAN_B, "posts": POSTS, "board": BOARD, "room": ROOM}


# The held-out set's scenes (held_out.py): the layouts above moved and resized, and a new one.
ENCLOSURE_XY = (5.79, 5.49)
MATERIALS = ("plywood", "brick", "cinder_block", "concrete")


def _inside(lo, hi, margin=0.05):
    """A box's xy footprint shifted back inside the enclosure."""
    lo, hi = list(lo), list(hi)
    for k, limit in enumerate(ENCLOSURE_XY):
        shift = max(0.0, margin - lo[k]) - max(0.0, hi[k] - (limit - margin))
        lo[k], hi[k] = lo[k] + shift, hi[k] + shift
    return lo, hi


def jittered(scene, rng, shift_m=0.35, size=(0.8, 1.25), keep_walls=False):
    """The scene with each floor-standing box and post moved by up to shift_m and its size and
    height scaled within `size`; stacked boxes and, with keep_walls, boxes over 2 m tall (walls)
    stay. Wires move in height by up to 0.2 m. The same layout family, another geometry."""
    out = {k: v for k, v in scene.items() if k not in ("boxes", "cylinders", "wires")}
    out["boxes"] = []
    for box in scene.get("boxes", []):
        lo, hi = list(box["min"]), list(box["max"])
        wall = keep_walls and hi[2] >= 2.0
        if lo[2] == 0.0 and not wall:
            centre = [(lo[k] + hi[k]) / 2 + rng.uniform(-shift_m, shift_m) for k in range(2)]
            half = [(hi[k] - lo[k]) / 2 * rng.uniform(*size) for k in range(2)]
            lo[:2] = [centre[k] - half[k] for k in range(2)]
            hi[:2] = [centre[k] + half[k] for k in range(2)]
            hi[2] = min(1.3, hi[2] * rng.uniform(*size))
            lo, hi = _inside(lo, hi)
        out["boxes"].append(_box([round(v, 3) for v in lo], [round(v, 3) for v in hi],
                                 box["material"]))
    out["cylinders"] = []
    for cyl in scene.get("cylinders", []):
        x, y, _ = cyl["base"]
        x = float(np.clip(x + rng.uniform(-shift_m, shift_m), 0.2, ENCLOSURE_XY[0] - 0.2))
        y = float(np.clip(y + rng.uniform(-shift_m, shift_m), 0.2, ENCLOSURE_XY[1] - 0.2))
        height = min(1.7, cyl["height"] * rng.uniform(*size))
        out["cylinders"].append(_post(round(x, 3), round(y, 3), cyl["radius"], round(height, 3),
                                      cyl["material"]))
    if scene.get("wires"):
        out["wires"] = []
        for wire in scene["wires"]:
            dz = rng.uniform(-0.2, 0.2)
            out["wires"].append({"a": [wire["a"][0], wire["a"][1], round(wire["a"][2] + dz, 3)],
                                 "b": [wire["b"][0], wire["b"][1], round(wire["b"][2] + dz, 3)],
                                 "radius": wire["radius"]})
    return out


def blocks(rng):
    """A new downward layout: six to nine boxes of random footprint and height, two to four
    posts and a wire across, none of them where the catalogue's scenes have theirs."""
    boxes = []
    for _ in range(int(rng.integers(6, 10))):
        w, d = rng.uniform(0.3, 1.1, 2)
        x, y = rng.uniform(0.2, ENCLOSURE_XY[0] - 0.2 - w), rng.uniform(0.2, ENCLOSURE_XY[1] - 0.2 - d)
        h = rng.uniform(0.15, 1.2)
        boxes.append(_box([round(x, 3), round(y, 3), 0.0],
                          [round(x + w, 3), round(y + d, 3), round(h, 3)],
                          MATERIALS[int(rng.integers(len(MATERIALS)))]))
    posts = [_post(round(float(rng.uniform(0.3, 5.4)), 3), round(float(rng.uniform(0.3, 5.1)), 3),
                   round(float(rng.uniform(0.04, 0.14)), 3), round(float(rng.uniform(0.6, 1.6)), 3))
             for _ in range(int(rng.integers(2, 5)))]
    z = round(float(rng.uniform(1.0, 1.5)), 3)
    if rng.random() < 0.5:
        y = round(float(rng.uniform(1.0, 4.5)), 3)
        wire = {"a": [0.3, y, z], "b": [5.5, y, z], "radius": 0.004}
    else:
        x = round(float(rng.uniform(1.0, 4.8)), 3)
        wire = {"a": [x, 0.3, z], "b": [x, 5.2, z], "radius": 0.004}
    return {"format": "sistr-scene/1", "floor_z": 0.0, "boxes": boxes, "cylinders": posts,
            "wires": [wire]}


def board_at(distance_m):
    """The characterisation's board at another distance from a level scanner at x = 1.5 m."""
    x = round(1.5 + distance_m, 3)
    return {"format": "sistr-scene/1", "floor_z": 0.0,
            "boxes": [_box((x, 2.185, 0.50), (x + 0.02, 3.215, 1.50), "white_paper")]}
