#pragma once
// What `sistr map` writes (docs/mapping.md): the corrected poses, the point cloud and the
// elevation image. World frame W, metres; image row 0 is the largest y (north up), column 0 the
// smallest x.
#include <Eigen/Core>
#include <filesystem>
#include <vector>

#include "sistr/core/pose.hpp"
#include "sistr/mapping/mapping.hpp"

namespace sistr::mapping {

// poses.csv: header `t,x,y,z,roll,pitch,yaw`, one row per scan, angles in (-pi, pi], every number
// in the shortest form that reads back to the same double.
void WritePosesCsv(const std::filesystem::path& file, const std::vector<double>& t,
                   const std::vector<Pose>& poses);
// Reads a poses.csv as WritePosesCsv writes it; errors name file, line and column.
void ReadPosesCsv(const std::filesystem::path& file, std::vector<double>& t,
                  std::vector<Pose>& poses);

// map.ply: binary little-endian PLY, float x y z per vertex (CloudCompare, PCL's
// pcl::io::loadPLYFile), written by recording/ply_points.hpp.
void WriteMapPly(const std::filesystem::path& file, const std::vector<Eigen::Vector3d>& points_w);

// Mean z of the points in each cell of a regular x-y grid; NaN where no point fell.
struct ElevationMap {
    double origin_x = 0.0;  // x of column 0's left edge
    double origin_y = 0.0;  // y of the last row's bottom edge
    double cell_m = 0.0;
    int cols = 0;
    int rows = 0;
    std::vector<float> z;  // row-major, rows * cols

    float At(int row, int col) const { return z[static_cast<std::size_t>(row) * cols + col]; }
    // The cell holding (x, y); false outside the grid.
    bool CellOf(double x, double y, int& row, int& col) const;
};

// The elevation image's cell (m) when none is given: 2 cm for a 6-DOF map (the rig's few metres),
// 5 cm for a planar one (a robot's floor plan spans tens of metres).
double DefaultElevationCell(MappingDof dof);

// Grid over the points' x-y extent; the cell is enlarged (doubled) until the grid has at most
// max_cells cells.
ElevationMap ComputeElevation(const std::vector<Eigen::Vector3d>& points_w, double cell_m,
                              std::size_t max_cells = 16'000'000);

// PNG, 8-bit grey: z_min (the lowest cell) -> 1, z_max -> 255, empty -> 0; and a 32-bit float
// single-channel TIFF of z in metres, NaN where empty.
void WriteElevationImages(const ElevationMap& map, const std::filesystem::path& png,
                          const std::filesystem::path& tiff, double& z_min, double& z_max);

}  // namespace sistr::mapping
