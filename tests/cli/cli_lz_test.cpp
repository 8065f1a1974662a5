// `sistr lz` end to end: a PLY map of a pad among blocks (binary and ASCII, file or map
// directory), bad input with its messages, and the seed paper's field test (Fig. 8): the
// field_smoke.yaml run, then its two passes analysed.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "cli_support.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr double kPadX = 3.0, kPadY = 2.5;

// Ground 0 with 0.3 m blocks on 0.5 m tiles except a 2.4 m pad centred at (kPadX, kPadY), one
// point every 5 cm over 6 x 5 m, written as an ASCII PLY.
fs::path WritePadMap(const fs::path& file) {
    std::ostringstream vertices;
    int n = 0;
    for (int j = 0; j <= 100; ++j) {
        for (int i = 0; i <= 120; ++i) {
            const double x = i * 0.05, y = j * 0.05;
            const bool pad = std::abs(x - kPadX) <= 1.2 && std::abs(y - kPadY) <= 1.2;
            const bool block = (static_cast<int>(x / 0.5) + static_cast<int>(y / 0.5)) % 2 == 0;
            vertices << x << ' ' << y << ' ' << (pad || !block ? 0.0 : 0.3) << " 255\n";
            ++n;
        }
    }
    std::ofstream(file)
        << "ply\nformat ascii 1.0\nelement vertex " << n
        << "\nproperty double x\nproperty double y\nproperty double z\nproperty uchar intensity\n"
           "end_header\n"
        << vertices.str();
    return file;
}

Json ReadJson(const fs::path& file) {
    std::ifstream in(file);
    EXPECT_TRUE(in.good()) << file;
    return Json::parse(in);
}

void ExpectSixPanels(const fs::path& dir) {
    for (const char* png :
         {"lz_a_input_3d.png", "lz_b_overhead_elevation.png", "lz_c_output_site.png",
          "lz_d_slope_cost.png", "lz_e_roughness_cost.png", "lz_f_total_cost.png"}) {
        EXPECT_GT(PngSize(dir / png).first, 0) << png;
    }
}

TEST(CliLz, FindsThePadOfAPlyMapAndWritesTheSixPanelsAndTheJson) {
    TempDir dir("cli-lz-map");
    fs::create_directories(dir / "mapped");
    WritePadMap(dir / "mapped" / "map.ply");
    for (const fs::path& input : {dir / "mapped" / "map.ply", dir / "mapped"}) {
        const fs::path out = dir / ("out-" + input.filename().string());
        const CommandResult r =
            RunSistr({"lz", input.string(), "--rotor-diameter", "2.0", "--out", out.string()});
        ASSERT_EQ(r.status, 0) << r.err;
        const Json j = ReadJson(out / "landing_zone.json");
        ASSERT_TRUE(j["found"].get<bool>()) << j.dump();
        // The safe centres lie within (2.4 - 2.0) / 2 = 0.2 m of the pad's centre.
        EXPECT_NEAR(j["x"].get<double>(), kPadX, 0.2);
        EXPECT_NEAR(j["y"].get<double>(), kPadY, 0.2);
        EXPECT_NEAR(j["slope_deg"].get<double>(), 0.0, 1e-6);
        EXPECT_NEAR(j["roughness_m"].get<double>(), 0.0, 1e-6);
        EXPECT_GE(j["margin_m"].get<double>(), -1e-9);
        EXPECT_LE(j["margin_m"].get<double>(), 0.25);
        EXPECT_EQ(j["grid"]["cell_m"].get<double>(), 0.05);  // rotor / 40
        EXPECT_EQ(j["points"].get<int>(), 121 * 101);
        ExpectSixPanels(out);
        EXPECT_TRUE(fs::exists(out / "landing_zone.html"));
    }
}

TEST(CliLz, ARotorWiderThanThePadFindsNothingAndSaysWhy) {
    TempDir dir("cli-lz-wide");
    const fs::path map = WritePadMap(dir / "map.ply");
    const CommandResult r =
        RunSistr({"lz", map.string(), "--rotor-diameter", "2.6", "--out", (dir / "out").string()});
    ASSERT_EQ(r.status, 0) << r.err;
    const Json j = ReadJson(dir / "out" / "landing_zone.json");
    EXPECT_FALSE(j["found"].get<bool>());
    EXPECT_NE(j["reason"].get<std::string>().find("no site fits the 2.60 m rotor"),
              std::string::npos)
        << j.dump();
    ExpectSixPanels(dir / "out");
}

TEST(CliLz, BadInputIsAClearError) {
    TempDir dir("cli-lz-bad");
    const fs::path map = WritePadMap(dir / "map.ply");
    struct Case {
        std::vector<std::string> args;
        std::string message;
    };
    const fs::path empty = dir.Write("empty.ply",
                                     "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                                     "property float y\nproperty float z\nend_header\n");
    const fs::path small =
        dir.Write("small.ply",
                  "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                  "property float y\nproperty float z\nend_header\n0 0 0\n1 0 0\n0 1 0\n");
    const fs::path nan =
        dir.Write("nan.ply",
                  "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                  "property float y\nproperty float z\nend_header\n0 0 0\n5 0 nan\n0 5 0\n");
    const std::vector<Case> cases = {
        {{"lz", map.string(), "--rotor-diameter", "0", "--out", (dir / "o1").string()},
         "--rotor-diameter: must be > 0 m"},
        {{"lz", map.string(), "--rotor-diameter", "-1", "--out", (dir / "o2").string()},
         "--rotor-diameter: must be > 0 m"},
        {{"lz", empty.string(), "--out", (dir / "o3").string()}, "the map has no points"},
        {{"lz", small.string(), "--out", (dir / "o4").string()}, "smaller than the rotor diameter"},
        {{"lz", nan.string(), "--out", (dir / "o5").string()},
         "point 1 has a non-finite coordinate"},
        {{"lz", (dir / "nowhere").string(), "--out", (dir / "o6").string()}, "nowhere"},
    };
    for (const Case& c : cases) {
        const CommandResult r = RunSistr(c.args);
        EXPECT_EQ(r.status, 1) << c.message;
        EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    }
}

// The seed paper's field test (section 5, Fig. 8) on the simulated rig: clear air, then a smoke
// candle 1.65 m to the right of the track (y 1.25 against y 2.9) with downwash clearing.
TEST(CliLz, FieldTestFindsTheFlatRegionInBothPassesAndTheSmokesFalseObstacleOnTheRight) {
    TempDir dir("cli-lz-field");
    const fs::path rec = dir / "rec";
    const CommandResult run =
        RunSistr({"run", ExamplePath("field_smoke.yaml").string(), "--out", rec.string()});
    ASSERT_EQ(run.status, 0) << run.err;
    // The analysis reads no scene: remove it, as a field recording has none.
    fs::remove(rec / "scene.json");
    const CommandResult lz =
        RunSistr({"lz", rec.string(), "--out", (dir / "lz").string(), "--split-at-events"});
    ASSERT_EQ(lz.status, 0) << lz.err;
    ExpectSixPanels(dir / "lz" / "pass-2");
    const Json clear = ReadJson(dir / "lz" / "pass-1" / "landing_zone.json");
    const Json smoke = ReadJson(dir / "lz" / "pass-2" / "landing_zone.json");
    for (const Json* j : {&clear, &smoke}) {
        // The paved area is x 2.8-5.8, y 1.1-4.4; mapped up to x 5.3 + 0.04.
        ASSERT_TRUE((*j)["found"].get<bool>()) << j->dump();
        EXPECT_GT((*j)["x"].get<double>(), 2.8 + 1.0 - 0.05);
        EXPECT_GT((*j)["y"].get<double>(), 1.1 + 1.0 - 0.05);
        EXPECT_LT((*j)["y"].get<double>(), 4.4 - 1.0 + 0.05);
        EXPECT_LT((*j)["slope_deg"].get<double>(), 1.0);
        EXPECT_LT((*j)["roughness_m"].get<double>(), 0.06);
        // Over the landing area the scan is flat beneath the aircraft in both passes.
        const Json& hover = (*j)["flatness"]["hover"];
        EXPECT_TRUE(hover["flat"].get<bool>()) << hover.dump();
        EXPECT_NEAR(hover["sensor_x"].get<double>(), 4.3, 0.05);
    }
    // With smoke the site keeps its disc clear of the plume (y 0.95-1.55).
    EXPECT_GT(smoke["y"].get<double>() - 1.0, 1.55);
    // The smoke's false obstacle: on the right, nearer and taller than the bushes that are the
    // right side's nearest obstacle in clear air; the left side (bushes) is unchanged.
    const Json& right_clear = clear["flatness"]["hover"]["above_ground_right"];
    const Json& right_smoke = smoke["flatness"]["hover"]["above_ground_right"];
    EXPECT_NEAR(right_clear["nearest_m"].get<double>(), 2.9 - 1.1, 0.1);  // the bushes' edge
    EXPECT_LT(right_clear["tallest_m"].get<double>(), 1.3);
    EXPECT_NEAR(right_smoke["nearest_m"].get<double>(), 2.9 - 1.55, 0.15);  // the plume's face
    EXPECT_GT(right_smoke["tallest_m"].get<double>(), 2.0);
    // The same run from the native store (sistr run recorded it there too) lands the same.
    const CommandResult stored =
        RunSistr({"lz", "field-smoke", "--store", (dir / "runs.sqlite").string(), "--out",
                  (dir / "lz-store").string()});
    ASSERT_EQ(stored.status, 0) << stored.err;
    const Json whole = ReadJson(dir / "lz" / "landing_zone.json");
    const Json whole_stored = ReadJson(dir / "lz-store" / "landing_zone.json");
    EXPECT_EQ(whole_stored["x"], whole["x"]);
    EXPECT_EQ(whole_stored["y"], whole["y"]);
    const Json& left_clear = clear["flatness"]["hover"]["above_ground_left"];
    const Json& left_smoke = smoke["flatness"]["hover"]["above_ground_left"];
    EXPECT_NEAR(left_smoke["nearest_m"].get<double>(), left_clear["nearest_m"].get<double>(), 0.1);
    EXPECT_LT(left_smoke["tallest_m"].get<double>(), 1.3);
}

}  // namespace
}  // namespace sistr::testing
