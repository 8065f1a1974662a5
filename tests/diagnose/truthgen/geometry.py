"""Frames and beams of recording-format.md section 1, written from the spec alone.

Pose (x, y, z, roll, pitch, yaw): R = Rz(yaw) * Ry(pitch) * Rx(roll) maps the frame's vectors
into its parent. Beam i of an LMS200 with fov_deg / res_deg has angle
phi_i = (90 - fov/2) + i * res (deg) and direction in the sensor frame (sin phi, -cos phi, 0).
"""
import numpy as np


def rotation(roll, pitch, yaw):
    """R = Rz(yaw) Ry(pitch) Rx(roll) for scalars or equal-length arrays; shape (..., 3, 3)."""
    roll, pitch, yaw = np.broadcast_arrays(np.asarray(roll, float), np.asarray(pitch, float),
                                           np.asarray(yaw, float))
    cr, sr = np.cos(roll), np.sin(roll)
    cp, sp = np.cos(pitch), np.sin(pitch)
    cy, sy = np.cos(yaw), np.sin(yaw)
    r = np.empty(roll.shape + (3, 3))
    r[..., 0, 0] = cy * cp
    r[..., 0, 1] = cy * sp * sr - sy * cr
    r[..., 0, 2] = cy * sp * cr + sy * sr
    r[..., 1, 0] = sy * cp
    r[..., 1, 1] = sy * sp * sr + cy * cr
    r[..., 1, 2] = sy * sp * cr - cy * sr
    r[..., 2, 0] = -sp
    r[..., 2, 1] = cp * sr
    r[..., 2, 2] = cp * cr
    return r


def beam_count(fov_deg, res_deg):
    return int(round(fov_deg / res_deg)) + 1


def beam_angles_rad(fov_deg, res_deg):
    n = beam_count(fov_deg, res_deg)
    return np.radians((90.0 - fov_deg / 2.0) + np.arange(n) * res_deg)


def beam_directions_sensor(fov_deg, res_deg):
    """Unit beam directions in S, shape (N, 3)."""
    phi = beam_angles_rad(fov_deg, res_deg)
    return np.stack([np.sin(phi), -np.cos(phi), np.zeros_like(phi)], axis=1)


def sensor_rays_world(carriage_pose, mount_xyz, R_carriage_sensor, d_sensor):
    """Origins (M, 3) and directions (M, N, 3) in W of the beams d_sensor (N, 3) for M carriage
    poses (M, 6): p_W = t_WC + R_WC (t_CS + R_CS p_S)."""
    pose = np.atleast_2d(carriage_pose)
    R_wc = rotation(pose[:, 3], pose[:, 4], pose[:, 5])
    origin = pose[:, :3] + R_wc @ np.asarray(mount_xyz, float)
    R_ws = R_wc @ R_carriage_sensor
    directions = np.einsum("mij,nj->mni", R_ws, d_sensor)
    return origin, directions
