"""Writes a recording directory exactly as recording-format.md section 3 lays it out."""
import json
import os

from .gantry import AXES

GANTRY_HEADER = ",".join(["t"] + ["cmd_" + a for a in AXES] + ["enc_" + a for a in AXES])


def _write_json(path, value):
    with open(path, "w") as f:
        json.dump(value, f, indent=2)
        f.write("\n")


def write_recording(directory, case, scene, gantry, scan_stamps, counts):
    os.makedirs(directory, exist_ok=True)
    _write_json(os.path.join(directory, "recording.json"), {
        "format": "sistr-recording/1",
        "name": case.name,
        "sensor": {
            "model": "LMS200",
            "fov_deg": case.fov_deg,
            "res_deg": case.res_deg,
            "units": case.units,
            "max_range_m": case.max_range_m,
            "mount": {"xyz": case.mount_xyz, "rpy": case.mount_rpy},
        },
        "scene": "scene.json",
        "notes": "written by the sistr truth generator (tests/diagnose), an implementation of "
                 "the recording format that shares no code with the project",
    })
    _write_json(os.path.join(directory, "scene.json"), scene)
    with open(os.path.join(directory, "gantry.csv"), "w") as f:
        f.write(GANTRY_HEADER + "\n")
        for t, cmd, enc in zip(gantry.t_rig, gantry.cmd_rig, gantry.enc_rig):
            f.write(f"{t:.2f}," + ",".join(f"{v:.6f}" for v in cmd) + ","
                    + ",".join(f"{v:.5f}" for v in enc) + "\n")
    n_beams = counts.shape[1]
    with open(os.path.join(directory, "scans.csv"), "w") as f:
        f.write(",".join(["t"] + [f"r{i}" for i in range(n_beams)]) + "\n")
        for t, row in zip(scan_stamps, counts):
            f.write(f"{t:.6f}," + ",".join(map(str, row.tolist())) + "\n")


def write_answer(path, answer):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    _write_json(path, answer)
