"""mixed_pixels: a beam has a footprint; at a depth edge it returns a range between the surfaces.

Model: the beam is a cone of full angle beam_divergence_rad (footprint diameter = range x
divergence; the physics reference gives about 1 cm per metre) with uniform energy. It is
sampled by SUBRAYS directions spread evenly over the disc (a Vogel spiral). A beam whose centre
and four rim points (the ends of the footprint's in-plane and out-of-plane diameters) hit one
surface is not at an edge and reads the centre ray's range, as in the nominal model. Otherwise,
where the sub-rays hit different surfaces (a depth edge), the return is the energy-weighted
mean of the sub-ray ranges; sub-rays that hit nothing carry no echo, and with fewer than half
of them hitting anything the beam reports no return.
"""
import numpy as np

SUBRAYS = 12
_GOLDEN_ANGLE = np.pi * (3.0 - np.sqrt(5.0))


def footprint_offsets(divergence_rad):
    """(SUBRAYS, 2) angular offsets (in-plane, out-of-plane) covering the disc evenly."""
    k = np.arange(SUBRAYS)
    radius = 0.5 * divergence_rad * np.sqrt((k + 0.5) / SUBRAYS)
    angle = k * _GOLDEN_ANGLE
    return np.stack([radius * np.cos(angle), radius * np.sin(angle)], axis=1)


def rim_offsets(divergence_rad):
    r = 0.5 * divergence_rad
    return np.array([[r, 0.0], [-r, 0.0], [0.0, r], [0.0, -r]])


def offset_directions_sensor(beam_angles_rad, offsets):
    """(N, K, 3) unit directions in S around each beam d = (sin phi, -cos phi, 0), offset by
    angles (K, 2) along the in-plane normal (cos phi, sin phi, 0) and the scan-plane normal z."""
    phi = beam_angles_rad[:, None]
    a, b = offsets[None, :, 0], offsets[None, :, 1]
    d = np.stack([np.sin(phi) + a * np.cos(phi), -np.cos(phi) + a * np.sin(phi),
                  np.broadcast_to(b, (len(beam_angles_rad), len(offsets)))], axis=2)
    return d / np.linalg.norm(d, axis=2, keepdims=True)


def footprint_range(centre_t, sub_t, sub_surface):
    """Range of each beam at a candidate edge given its centre ray (n,) and sub-rays (n, K)."""
    hits = np.isfinite(sub_t)
    n_hits = hits.sum(axis=1)
    first = sub_surface[:, :1]
    edge = np.any(sub_surface != first, axis=1)
    mean_t = np.where(hits, sub_t, 0.0).sum(axis=1) / np.maximum(n_hits, 1)
    mixed = np.where(n_hits * 2 >= SUBRAYS, mean_t, np.inf)
    return np.where(edge, mixed, centre_t)
