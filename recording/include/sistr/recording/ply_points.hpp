#pragma once
// The project's one PLY codec (Turk's polygon file format as CloudCompare and PCL read it) for
// point clouds in the world frame W, metres: the mapper writes map.ply with it and the
// landing-zone analysis reads any PLY map with it.
#include <Eigen/Core>
#include <filesystem>
#include <string_view>
#include <vector>

namespace sistr::recording {

// Reads the vertices' x, y, z of a PLY file (format ascii 1.0, binary_little_endian 1.0 or
// binary_big_endian 1.0; other elements and properties are skipped). Throws sistr::Error naming
// the file, the header line or the vertex, and what was expected.
std::vector<Eigen::Vector3d> ReadPlyPoints(const std::filesystem::path& ply);

// How the vertices are stored: binary little-endian double or float (float: half the size, and
// about 0.1 mm at 1 km, enough for a map), or ASCII with 17 significant digits (exact).
enum class PlyEncoding { kBinaryDouble, kBinaryFloat, kAscii };

// Writes points_w as vertex x, y, z under one `comment` header line; throws sistr::Error naming
// the file when it cannot be created or written.
void WritePlyPoints(const std::filesystem::path& ply, const std::vector<Eigen::Vector3d>& points_w,
                    PlyEncoding encoding = PlyEncoding::kBinaryDouble,
                    std::string_view comment = "sistr point cloud, W frame, m");

}  // namespace sistr::recording
