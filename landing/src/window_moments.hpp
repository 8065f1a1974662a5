#pragma once
// The moments a least-squares plane needs, and the plane they give. Coordinates u (column) and
// v (row) are in cells from any fixed origin, z in metres from a reference height; the same
// solve serves the running-window and the direct fits, so the two differ only in how the sums
// are formed.
#include <array>

#include "sistr/landing/landing_plane_fit.hpp"

namespace sistr::landing {

// Sums over a window's known cells of 1, u, v, uu, uv, vv, z, uz, vz, zz.
enum Moment { kN, kU, kV, kUU, kUV, kVV, kZ, kUZ, kVZ, kZZ, kMomentCount };
using Moments = std::array<double, kMomentCount>;

inline void CellMoments(double u, double v, double z, Moments& m) {
    m[kN] = 1.0, m[kU] = u, m[kV] = v, m[kUU] = u * u, m[kUV] = u * v, m[kVV] = v * v;
    m[kZ] = z, m[kUZ] = u * z, m[kVZ] = v * z, m[kZZ] = z * z;
}

// The plane of the moments, evaluated at the window centre (u_c, v_c); z_ref is added back.
// window_area is (2 h + 1)^2: `full` when every cell of it was known.
WindowPlane PlaneFromMoments(const Moments& s, double u_c, double v_c, double z_ref_m,
                             double cell_m, int window_area, double min_known_fraction);

}  // namespace sistr::landing
