#include "sistr/mapping/mapping_outputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "pose_math.hpp"
#include "sistr/core/error.hpp"
#include "sistr/recording/csv_writer.hpp"
#include "sistr/recording/ply_points.hpp"

namespace sistr::mapping {

void WritePosesCsv(const std::filesystem::path& file, const std::vector<double>& t,
                   const std::vector<Pose>& poses) {
    recording::CsvWriter csv(file, "t,x,y,z,roll,pitch,yaw");
    for (std::size_t s = 0; s < poses.size(); ++s) {
        const auto& v = poses[s].values;
        recording::CsvRow row;
        row.Number(t[s]).Number(v[0]).Number(v[1]).Number(v[2]);
        for (int k = 3; k < 6; ++k) row.Number(mapping::WrapAngle(v[k]));
        csv.Write(row);
    }
    csv.Close();
}

void ReadPosesCsv(const std::filesystem::path& file, std::vector<double>& t,
                  std::vector<Pose>& poses) {
    std::ifstream in(file);
    if (!in) throw Error(file.string() + ": cannot open");
    std::string line;
    std::getline(in, line);
    if (line != "t,x,y,z,roll,pitch,yaw") {
        throw Error(file.string() + " line 1: header '" + line +
                    "', expected 't,x,y,z,roll,pitch,yaw'");
    }
    t.clear();
    poses.clear();
    for (std::size_t number = 2; std::getline(in, line); ++number) {
        if (line.empty()) continue;
        std::stringstream fields(line);
        std::string field;
        double values[7];
        int column = 0;
        for (; column < 7 && std::getline(fields, field, ','); ++column) {
            char* end = nullptr;
            values[column] = std::strtod(field.c_str(), &end);
            if (end == field.c_str() || *end != '\0' || !std::isfinite(values[column])) {
                throw Error(file.string() + " line " + std::to_string(number) + " column " +
                            std::to_string(column + 1) + ": '" + field +
                            "' is not a finite number");
            }
        }
        if (column != 7 || std::getline(fields, field, ',')) {
            throw Error(file.string() + " line " + std::to_string(number) + ": expected 7 fields");
        }
        t.push_back(values[0]);
        poses.push_back(
            Pose::FromXyzRpy(values[1], values[2], values[3], values[4], values[5], values[6]));
    }
}

void WriteMapPly(const std::filesystem::path& file, const std::vector<Eigen::Vector3d>& points_w) {
    recording::WritePlyPoints(file, points_w, recording::PlyEncoding::kBinaryFloat,
                              "sistr map: world frame W, metres");
}

double DefaultElevationCell(MappingDof dof) { return dof == MappingDof::kPlanar ? 0.05 : 0.02; }

bool ElevationMap::CellOf(double x, double y, int& row, int& col) const {
    const double c = std::floor((x - origin_x) / cell_m);
    const double r = std::floor((origin_y + rows * cell_m - y) / cell_m);
    if (c < 0 || r < 0 || c >= cols || r >= rows) return false;
    row = static_cast<int>(r);
    col = static_cast<int>(c);
    return true;
}

ElevationMap ComputeElevation(const std::vector<Eigen::Vector3d>& points_w, double cell_m,
                              std::size_t max_cells) {
    if (!(cell_m > 0.0))
        throw Error("elevation cell size " + std::to_string(cell_m) + " m must be > 0");
    ElevationMap map;
    if (points_w.empty()) return map;
    Eigen::Vector2d lo = points_w.front().head<2>(), hi = lo;
    for (const Eigen::Vector3d& p : points_w) {
        lo = lo.cwiseMin(p.head<2>());
        hi = hi.cwiseMax(p.head<2>());
    }
    map.cell_m = cell_m;
    for (;;) {
        map.cols = static_cast<int>(std::floor((hi.x() - lo.x()) / map.cell_m)) + 1;
        map.rows = static_cast<int>(std::floor((hi.y() - lo.y()) / map.cell_m)) + 1;
        if (static_cast<std::size_t>(map.cols) * static_cast<std::size_t>(map.rows) <= max_cells)
            break;
        map.cell_m *= 2.0;
    }
    map.origin_x = lo.x();
    map.origin_y = lo.y();
    std::vector<double> sum(static_cast<std::size_t>(map.cols) * map.rows, 0.0);
    std::vector<int> count(sum.size(), 0);
    for (const Eigen::Vector3d& p : points_w) {
        int row = 0, col = 0;
        const int c = std::min(static_cast<int>((p.x() - lo.x()) / map.cell_m), map.cols - 1);
        const int r = std::min(static_cast<int>((p.y() - lo.y()) / map.cell_m), map.rows - 1);
        col = c;
        row = map.rows - 1 - r;
        const std::size_t k = static_cast<std::size_t>(row) * map.cols + col;
        sum[k] += p.z();
        ++count[k];
    }
    // origin_y is the bottom edge of the last row.
    map.z.assign(sum.size(), std::numeric_limits<float>::quiet_NaN());
    for (std::size_t k = 0; k < sum.size(); ++k) {
        if (count[k] > 0) map.z[k] = static_cast<float>(sum[k] / count[k]);
    }
    return map;
}

void WriteElevationImages(const ElevationMap& map, const std::filesystem::path& png,
                          const std::filesystem::path& tiff, double& z_min, double& z_max) {
    if (map.z.empty()) throw Error("elevation image: the map has no points");
    z_min = std::numeric_limits<double>::infinity();
    z_max = -z_min;
    for (float z : map.z) {
        if (std::isnan(z)) continue;
        z_min = std::min(z_min, static_cast<double>(z));
        z_max = std::max(z_max, static_cast<double>(z));
    }
    cv::Mat metres(map.rows, map.cols, CV_32FC1, const_cast<float*>(map.z.data()));
    cv::Mat grey(map.rows, map.cols, CV_8UC1);
    const double span = z_max > z_min ? z_max - z_min : 1.0;
    for (int r = 0; r < map.rows; ++r) {
        for (int c = 0; c < map.cols; ++c) {
            const float z = map.At(r, c);
            grey.at<unsigned char>(r, c) =
                std::isnan(z)
                    ? 0
                    : static_cast<unsigned char>(1 + std::lround(254.0 * (z - z_min) / span));
        }
    }
    if (!cv::imwrite(png.string(), grey))
        throw Error(png.string() + ": OpenCV could not write the PNG");
    if (!cv::imwrite(tiff.string(), metres))
        throw Error(tiff.string() + ": OpenCV could not write the TIFF");
}

std::vector<Eigen::Vector3d> WorldPoints(const MappingInput& input,
                                         const std::vector<Pose>& poses) {
    if (poses.size() != input.points_s.size()) {
        throw Error("WorldPoints: " + std::to_string(poses.size()) + " poses for " +
                    std::to_string(input.points_s.size()) + " scans");
    }
    const Eigen::Isometry3d T_cs = input.mount.Transform();
    std::vector<Eigen::Vector3d> points;
    for (std::size_t s = 0; s < poses.size(); ++s) {
        const Eigen::Isometry3d T_ws = poses[s].Transform() * T_cs;
        for (const Eigen::Vector2d& p : input.points_s[s])
            points.push_back(T_ws * Eigen::Vector3d(p.x(), p.y(), 0.0));
    }
    return points;
}

}  // namespace sistr::mapping
