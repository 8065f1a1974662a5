// The PLY codec: exact round trips of its own files, another tool's big-endian file with other
// properties and elements, and errors that name the file, the line and what was expected.
#include "sistr/recording/ply_points.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <fstream>

#include "sistr/core/error.hpp"
#include "temp_dir.hpp"

namespace sistr::recording {
namespace {

using sistr::testing::TempDir;

bool Contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

std::string ErrorOf(const std::filesystem::path& ply) {
    try {
        ReadPlyPoints(ply);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(PlyPoints, BinaryAndAsciiRoundTripsAreExact) {
    TempDir dir("ply");
    const std::vector<Eigen::Vector3d> points = {{1.5, -2.25, 0.125},
                                                 {1e-3, 123.456789012345, -7.0}};
    for (PlyEncoding encoding : {PlyEncoding::kBinaryDouble, PlyEncoding::kAscii}) {
        const auto file = dir / (encoding == PlyEncoding::kAscii ? "a.ply" : "b.ply");
        WritePlyPoints(file, points, encoding);
        const auto back = ReadPlyPoints(file);
        ASSERT_EQ(back.size(), points.size());
        for (std::size_t i = 0; i < points.size(); ++i) EXPECT_EQ(back[i], points[i]) << file;
    }
}

// map.ply's form: float vertices, so a point reads back as the float nearest each coordinate.
TEST(PlyPoints, FloatFilesHoldTheNearestFloatUnderTheirComment) {
    TempDir dir("ply");
    const std::vector<Eigen::Vector3d> points = {{0.1, -2.5, 1e6 + 0.3}};
    const auto file = dir / "f.ply";
    WritePlyPoints(file, points, PlyEncoding::kBinaryFloat, "a map, W, m");
    const auto back = ReadPlyPoints(file);
    ASSERT_EQ(back.size(), 1u);
    for (int k = 0; k < 3; ++k)
        EXPECT_EQ(back[0][k], static_cast<double>(static_cast<float>(points[0][k])));
    std::ifstream in(file, std::ios::binary);
    std::string header(135, '\0');
    in.read(header.data(), static_cast<std::streamsize>(header.size()));
    EXPECT_EQ(header,
              "ply\nformat binary_little_endian 1.0\ncomment a map, W, m\nelement vertex 1\n"
              "property float x\nproperty float y\nproperty float z\nend_header\n");
}

// A big-endian file as another tool writes it: float x y z among other properties, then faces.
TEST(PlyPoints, ReadsBigEndianFloatsAmongOtherPropertiesAndElements) {
    TempDir dir("ply");
    std::ofstream out(dir / "be.ply", std::ios::binary);
    out << "ply\r\nformat binary_big_endian 1.0\r\ncomment from elsewhere\r\nelement vertex 2\r\n"
           "property uchar red\r\nproperty float x\r\nproperty float y\r\nproperty float z\r\n"
           "property double confidence\r\nelement face 1\r\nproperty list uchar int "
           "vertex_indices\r\nend_header\r\n";
    auto put = [&out](auto value) {
        unsigned char bytes[sizeof value];
        std::memcpy(bytes, &value, sizeof value);
        if (std::endian::native == std::endian::little) std::reverse(bytes, bytes + sizeof value);
        out.write(reinterpret_cast<const char*>(bytes), sizeof value);
    };
    const float xyz[2][3] = {{0.5f, 1.25f, -3.0f}, {2.0f, 4.0f, 8.5f}};
    for (const auto& p : xyz) {
        put(std::uint8_t{200}), put(p[0]), put(p[1]), put(p[2]), put(0.75);
    }
    put(std::uint8_t{3}), put(std::int32_t{0}), put(std::int32_t{1}), put(std::int32_t{0});
    out.close();
    const auto points = ReadPlyPoints(dir / "be.ply");
    ASSERT_EQ(points.size(), 2u);
    EXPECT_EQ(points[0], Eigen::Vector3d(0.5, 1.25, -3.0));
    EXPECT_EQ(points[1], Eigen::Vector3d(2.0, 4.0, 8.5));
}

TEST(PlyPoints, ErrorsNameTheFileTheLineAndWhatWasExpected) {
    TempDir dir("ply");
    EXPECT_TRUE(Contains(ErrorOf(dir / "missing.ply"), "cannot open"));
    EXPECT_TRUE(Contains(ErrorOf(dir.Write("n.ply", "PLY\n")), "line 1: expected \"ply\""));
    EXPECT_TRUE(
        Contains(ErrorOf(dir.Write("f.ply", "ply\nformat binary_middle_endian 1.0\nend_header\n")),
                 "line 2: format \"binary_middle_endian\""));
    EXPECT_TRUE(
        Contains(ErrorOf(dir.Write("z.ply",
                                   "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                   "property float y\nend_header\n1 2\n")),
                 "element vertex has no scalar x, y and z"));
    EXPECT_TRUE(
        Contains(ErrorOf(dir.Write("t.ply",
                                   "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                                   "property float y\nproperty float z\nend_header\n1 2 3\n4 5\n")),
                 "line 9 (vertex 1): expected a number for z"));
    EXPECT_TRUE(
        Contains(ErrorOf(dir.Write("b.ply",
                                   "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                                   "property double x\nproperty double y\nproperty double z\n"
                                   "end_header\n0123456789")),
                 "vertex 0: the file ends inside the element's data"));
}

}  // namespace
}  // namespace sistr::recording
