// The experiment file's measured-value keys (sensor.mean, sensor.subrange, sensor.partial_scans,
// docs/experiments.md): what they parse to, and a value the LMS200 refuses named with the file,
// line, key, the value and what the unit takes.
#include <gtest/gtest.h>

#include "sistr/core/error.hpp"
#include "sistr/experiments/experiment.hpp"
#include "temp_dir.hpp"

namespace sistr::experiments {
namespace sensor_modes_test {

constexpr const char* kSweep = R"(name: s
kind: rig_sweep
path:
  start: {xyz: [1, 1, 2]}
  waypoints:
    - {xyz: [2, 1, 2], speed: 0.3}
)";

Experiment Load(const std::string& sensor_yaml) {
    const sistr::testing::TempDir dir("sensor-modes");
    return LoadExperiment(dir.Write("experiment.yaml", std::string(kSweep) + sensor_yaml));
}

std::string LoadError(const std::string& sensor_yaml) {
    try {
        Load(sensor_yaml);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(ExperimentSensorModes, MeanSubrangeAndPartialScansParseToTheirOutputs) {
    EXPECT_EQ(Load("sensor: {mean: 10}\n").sensor_link.output, sensor::MakeOutput(10, 0, 0, false));
    EXPECT_EQ(Load("sensor: {subrange: [1, 10]}\n").sensor_link.output,
              sensor::MakeOutput(0, 1, 10, false));
    const sensor::LmsOutput both =
        Load("sensor: {mean: 5, subrange: [100, 200]}\n").sensor_link.output;
    EXPECT_EQ(both.mode, sensor::LmsOutputMode::kMeanSubRange);
    EXPECT_EQ(both.samples, 5);
    EXPECT_EQ(both.first, 100);
    EXPECT_EQ(both.last, 200);
    EXPECT_EQ(Load("sensor: {fov_deg: 100, res_deg: 0.25, partial_scans: true}\n")
                  .sensor_link.output.mode,
              sensor::LmsOutputMode::kPartialScans);
    EXPECT_EQ(Load("").sensor_link.output.mode, sensor::LmsOutputMode::kAllValues);
}

TEST(ExperimentSensorModes, ASampleCountOutside2To250NamesFileLineKeyValueAndRange) {
    const std::string e = LoadError("sensor:\n  mean: 300\n");
    EXPECT_NE(e.find("experiment.yaml:8:"), std::string::npos) << e;
    EXPECT_NE(e.find("sensor.mean"), std::string::npos) << e;
    EXPECT_NE(e.find("300"), std::string::npos) << e;
    EXPECT_NE(e.find("2 to 250"), std::string::npos) << e;
}

TEST(ExperimentSensorModes, ASubRangePastTheVariantsLastValueNamesItsBounds) {
    const std::string e = LoadError("sensor:\n  res_deg: 1\n  subrange: [1, 200]\n");
    EXPECT_NE(e.find("experiment.yaml:9:"), std::string::npos) << e;
    EXPECT_NE(e.find("sensor.subrange"), std::string::npos) << e;
    EXPECT_NE(e.find("1-200"), std::string::npos) << e;
    EXPECT_NE(e.find("values 1 to 181"), std::string::npos) << e;
}

TEST(ExperimentSensorModes, MalformedValuesNameTheExpectedForm) {
    const std::string wrong_type = LoadError("sensor:\n  mean: lots\n");
    EXPECT_NE(wrong_type.find("experiment.yaml:8:"), std::string::npos) << wrong_type;
    EXPECT_NE(wrong_type.find("sensor.mean"), std::string::npos) << wrong_type;
    EXPECT_NE(wrong_type.find("lots"), std::string::npos) << wrong_type;
    const std::string three = LoadError("sensor:\n  subrange: [1, 2, 3]\n");
    EXPECT_NE(three.find("sensor.subrange: expected [FIRST, LAST]"), std::string::npos) << three;
    const std::string flag = LoadError("sensor:\n  partial_scans: often\n");
    EXPECT_NE(flag.find("sensor.partial_scans"), std::string::npos) << flag;
    EXPECT_NE(flag.find("often"), std::string::npos) << flag;
    const std::string mixed = LoadError("sensor: {mean: 4, partial_scans: true}\n");
    EXPECT_NE(mixed.find("partial scans come as measured"), std::string::npos) << mixed;
}

TEST(ExperimentSensorModes, TheEightyMetreRangeNeedsCentimetres) {
    EXPECT_EQ(Load("sensor: {units: cm, max_range_m: 80}\n").sensor.max_range_m, 80.0);
    const std::string e = LoadError("sensor:\n  units: mm\n  max_range_m: 80\n");
    EXPECT_NE(e.find("experiment.yaml:9:"), std::string::npos) << e;
    EXPECT_NE(e.find("sensor.max_range_m: expected at most 32.758"), std::string::npos) << e;
    EXPECT_NE(e.find("units: cm"), std::string::npos) << e;
    const std::string cm = LoadError("sensor:\n  units: cm\n  max_range_m: 90\n");
    EXPECT_NE(cm.find("expected at most 81.82"), std::string::npos) << cm;
}

TEST(ExperimentSensorModes, RangesBeyond8mInMmNeedThe16mOr32mMeasuringMode) {
    const Experiment e = Load("sensor: {units: mm, max_range_m: 20, measuring_mode: 32m}\n");
    EXPECT_EQ(e.sensor.max_range_m, 20.0);
    EXPECT_EQ(e.sensor_link.measuring_mode, std::optional<std::uint8_t>{0x06});
    EXPECT_EQ(Load("sensor: {max_range_m: 16, measuring_mode: 16m}\n").sensor_link.measuring_mode,
              std::optional<std::uint8_t>{0x04});
    EXPECT_EQ(Load("sensor: {max_range_m: 8}\n").sensor_link.measuring_mode, std::nullopt);
    EXPECT_EQ(Load("sensor: {max_range_m: 32.758, measuring_mode: 32m}\n").sensor.max_range_m,
              32.758);
    // In the unit's 8 m start mode a 20 m return would be "above maximum": refused, naming
    // the mode that carries it.
    const std::string eight = LoadError("sensor:\n  max_range_m: 20\n");
    EXPECT_NE(eight.find("experiment.yaml:8:"), std::string::npos) << eight;
    EXPECT_NE(eight.find("sensor.max_range_m: expected at most 8.182 in measuring_mode 8m"),
              std::string::npos)
        << eight;
    EXPECT_NE(eight.find("measuring_mode: 16m (to 16.374) or 32m (to 32.758)"), std::string::npos)
        << eight;
    EXPECT_NE(eight.find("got 20"), std::string::npos) << eight;
    const std::string sixteen = LoadError("sensor:\n  measuring_mode: 16m\n  max_range_m: 20\n");
    EXPECT_NE(sixteen.find("expected at most 16.374 in measuring_mode 16m"), std::string::npos)
        << sixteen;
    const std::string bad_mode = LoadError("sensor:\n  measuring_mode: 64m\n");
    EXPECT_NE(bad_mode.find("sensor.measuring_mode"), std::string::npos) << bad_mode;
    EXPECT_NE(bad_mode.find("64m"), std::string::npos) << bad_mode;
}

TEST(ExperimentSensorModes, FortyMetresInMmAreRefusedWithFileLineKeyValueAndExpected) {
    const std::string e =
        LoadError("sensor:\n  units: mm\n  measuring_mode: 32m\n  max_range_m: 40\n");
    EXPECT_NE(e.find("experiment.yaml:10:"), std::string::npos) << e;
    EXPECT_NE(e.find("sensor.max_range_m"), std::string::npos) << e;
    EXPECT_NE(e.find("got 40"), std::string::npos) << e;
    EXPECT_NE(e.find("expected at most 32.758 (mm: the 32 m measuring modes' 15 range bits"),
              std::string::npos)
        << e;
}

}  // namespace sensor_modes_test
}  // namespace sistr::experiments
