"""The LMS200's scans: beams cast from the true sensor pose at the true scan time.

Nominal: scans from the true carriage pose (no encoder noise), the mount and timing exactly as
declared, a sweep instantaneous at its timestamp. pose_latency makes the timestamp the true
time plus latency_s; mount_misalignment makes the true mount rotation the declared one times
R(roll, pitch, yaw); mixed_pixels and obscurant change what a beam returns. The held-out set's
physics outside the table (outside.py) moves the carriage the scans are taken from, the beams'
true angles, or adds a range error.
"""
import numpy as np

from . import geometry, incidence, mixed_pixels, obscurant, outside, ranges, raycast

SCANS_PER_CHUNK = 48   # bounds the memory of one ray-casting batch


def scan_times(case, latency_s):
    """True scan times from first_scan_s at the scan rate, while the stamp (true time plus
    latency) stays within the rig samples."""
    n = int(np.floor((case.duration_s - 0.01 - latency_s - case.first_scan_s) * case.scan_rate_hz))
    return case.first_scan_s + np.arange(n + 1) / case.scan_rate_hz


def true_mount_rotation(case, effects):
    R_cs = geometry.rotation(*case.mount_rpy)
    tilt = effects.get("mount_misalignment")
    if tilt:
        R_cs = R_cs @ geometry.rotation(tilt["roll"], tilt["pitch"], tilt["yaw"])
    return R_cs


def _cast(scene, O, R_ws, d_s, u):
    """First hits of K directions per beam: O (n, 3), R_ws (n, 3, 3), d_s (n, K, 3) in S,
    u (n, n_foliage) the beams' foliage draws, shared by their directions."""
    k = d_s.shape[1]
    D = np.einsum("rij,rkj->rki", R_ws, d_s).reshape(-1, 3)
    t, surface = raycast.first_hit(scene, np.repeat(O, k, axis=0), D, np.repeat(u, k, axis=0))
    return t.reshape(-1, k), surface.reshape(-1, k)


def _cast_chunk(scene, origin, R_ws, d_s, footprint, u):
    """True range (m, N) of the beams d_s (N, 3) of m scans; with a footprint (rim and sub-ray
    directions per beam), the footprint's range at depth edges."""
    m, n = len(origin), len(d_s)
    O = np.repeat(origin, n, axis=0)
    R_rows = np.repeat(R_ws, n, axis=0)
    beam_of_row = np.tile(np.arange(n), m)
    t, surface = _cast(scene, O, R_rows, d_s[beam_of_row, None, :], u)
    t, surface = t[:, 0], surface[:, 0]
    if footprint is not None:
        rim_s, sub_s = footprint
        _, rim_surface = _cast(scene, O, R_rows, rim_s[beam_of_row], u)
        edge = np.flatnonzero(np.any(rim_surface != surface[:, None], axis=1))
        if len(edge):
            sub_t, sub_surface = _cast(scene, O[edge], R_rows[edge], sub_s[beam_of_row[edge]],
                                       u[edge])
            t[edge] = mixed_pixels.footprint_range(t[edge], sub_t, sub_surface)
    return t.reshape(m, n)


def _incidence_chunk(scene, origin, R_ws, d_s, u):
    """Incidence (deg, m x N) of the centre rays of m scans."""
    n = len(d_s)
    O = np.repeat(origin, n, axis=0)
    D = np.einsum("rij,rj->ri", np.repeat(R_ws, n, axis=0), np.tile(d_s, (len(origin), 1)))
    t, surface = raycast.first_hit(scene, O, D, u)
    return incidence.incidence_deg(scene, O, D, t, surface).reshape(len(origin), n)


def _directions(angles):
    return np.stack([np.sin(angles), -np.cos(angles), np.zeros_like(angles)], axis=1)


def simulate(case, scene, gantry, rng_foliage, rng_smoke, rng_noise):
    effects = {e["name"]: e for e in case.effects}
    hidden = getattr(case, "outside", [])
    latency = effects.get("pose_latency", {}).get("latency_s", 0.0)
    t_true = scan_times(case, latency)
    poses = outside.true_poses(hidden, t_true, gantry.true_pose(t_true),
                               case.trajectory.knots[0][1][0])
    R_cs = true_mount_rotation(case, effects)
    angles = geometry.beam_angles_rad(case.fov_deg, case.res_deg)
    d_s = geometry.beam_directions_sensor(case.fov_deg, case.res_deg)
    true_angles = outside.beam_angles(hidden, angles)
    if true_angles is not angles:
        angles, d_s = true_angles, _directions(true_angles)
    incidence_m = np.zeros((len(t_true), len(d_s))) if outside.needs_incidence(hidden) else None
    footprint = None
    if "mixed_pixels" in effects:
        divergence = effects["mixed_pixels"]["beam_divergence_rad"]
        footprint = (
            mixed_pixels.offset_directions_sensor(angles, mixed_pixels.rim_offsets(divergence)),
            mixed_pixels.offset_directions_sensor(angles,
                                                  mixed_pixels.footprint_offsets(divergence)))
    n_foliage = len(scene.get("foliage", []))
    true_m = np.empty((len(t_true), len(d_s)))
    for start in range(0, len(t_true), SCANS_PER_CHUNK):
        chunk = slice(start, start + SCANS_PER_CHUNK)
        origin, _ = geometry.sensor_rays_world(poses[chunk], case.mount_xyz, R_cs, d_s[:1])
        R_wc = geometry.rotation(poses[chunk, 3], poses[chunk, 4], poses[chunk, 5])
        u = 1.0 - rng_foliage.random((len(origin) * len(d_s), n_foliage))
        true_m[chunk] = _cast_chunk(scene, origin, R_wc @ R_cs, d_s, footprint, u)
        if incidence_m is not None:
            incidence_m[chunk] = _incidence_chunk(scene, origin, R_wc @ R_cs, d_s, u)
    kind = np.full(true_m.shape, obscurant.TARGET)
    soft_m = np.zeros(true_m.shape)
    if "obscurant" in effects:
        kind, soft_m = obscurant.apply(true_m, t_true, angles, effects["obscurant"],
                                       effects.get("downwash_clearing"), rng_smoke)
    counts = ranges.measure(true_m, kind, soft_m, t_true, effects, case.units, case.max_range_m,
                            rng_noise, outside.range_error(hidden, true_m, t_true, incidence_m))
    return t_true + latency, counts
