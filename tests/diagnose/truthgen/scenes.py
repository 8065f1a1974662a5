"""The scenes of the catalogue (sistr-scene/1), inside the SISTR enclosure 5.79 x 5.49 x 6.10 m.

urban, urban_b and posts are looked at from above (a downward scanner at about 2 m, like the
urban mock-up); board is the characterisation (a white board 3 m in front of a level scanner);
room surrounds a level scanner with walls, a pillar and crates, so that its beams see ranges
from 1 to 5 m.
"""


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
