// The nominal model file (experiments/models/nominal.yaml): the built-in model is the committed
// file compiled in, a --model file is read over it key by key, and what the schema does not know
// or accept is refused naming the file, the line and the key.
#include "sistr/diagnose/nominal_model.hpp"

#include <gtest/gtest.h>

#include <string>

#include "sistr/core/error.hpp"
#include "temp_dir.hpp"

namespace sistr::diagnose {
namespace {

const std::filesystem::path kCommitted =
    std::filesystem::path(SISTR_SOURCE_DIR) / "experiments/models/nominal.yaml";

std::string ErrorOf(const std::filesystem::path& file) {
    try {
        LoadNominalModel(file);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(DiagnoseNominalModel, TheBuiltInModelIsTheCommittedFile) {
    NominalModel read = LoadNominalModel(kCommitted);
    EXPECT_EQ(read.file, kCommitted);
    read.file.clear();
    EXPECT_TRUE(read == BuiltInNominalModel());
    // Spot checks against the spec's section 5 and the file's own text.
    EXPECT_DOUBLE_EQ(BuiltInNominalModel().range_sd_m, 0.0111);
    EXPECT_DOUBLE_EQ(BuiltInNominalModel().min_speed_mps[1], 0.019);
    EXPECT_DOUBLE_EQ(BuiltInNominalModel().min_effect.bias_m, 0.003);
    EXPECT_EQ(BuiltInNominalModel().locate.block_beams, 8);
}

TEST(DiagnoseNominalModel, AModelFileReplacesOnlyTheKeysItGives) {
    const testing::TempDir dir("nominal-model");
    const NominalModel m =
        LoadNominalModel(dir.Write("m.yaml",
                                   "diagnose:\n  min_effect:\n    bias_m: 0.02\n  locate:\n"
                                   "    min_blocks: 5\n"));
    EXPECT_DOUBLE_EQ(m.min_effect.bias_m, 0.02);
    EXPECT_EQ(m.locate.min_blocks, 5);
    NominalModel expected = BuiltInNominalModel();
    expected.min_effect.bias_m = 0.02;
    expected.locate.min_blocks = 5;
    expected.file = dir / "m.yaml";
    EXPECT_TRUE(m == expected);
}

TEST(DiagnoseNominalModel, AnUnknownKeyIsRefusedNamingFileLineAndKey) {
    const testing::TempDir dir("nominal-model");
    const auto file =
        dir.Write("m.yaml", "range:\n  sd_m: 0.02\ndiagnose:\n  min_effect:\n    bias: 0.02\n");
    const std::string error = ErrorOf(file);
    EXPECT_NE(error.find(file.string() + ":5: diagnose.min_effect.bias: unknown key"),
              std::string::npos)
        << error;
    EXPECT_NE(error.find("bias_m"), std::string::npos) << error;  // what it expected
}

TEST(DiagnoseNominalModel, AWrongTypeIsRefusedNamingFileLineKeyAndValue) {
    const testing::TempDir dir("nominal-model");
    const auto words = dir.Write("a.yaml", "diagnose:\n  locate:\n    sigmas: six\n");
    EXPECT_NE(ErrorOf(words).find(words.string() + ":3: diagnose.locate.sigmas: expected a "
                                                   "finite number, got 'six'"),
              std::string::npos)
        << ErrorOf(words);
    const auto fraction = dir.Write("b.yaml", "diagnose:\n  max_effects: 2.5\n");
    EXPECT_NE(ErrorOf(fraction).find(fraction.string() +
                                     ":2: diagnose.max_effects: expected a whole number"),
              std::string::npos)
        << ErrorOf(fraction);
    const auto map = dir.Write("c.yaml", "gantry:\n  min_speed_mps: 0.01\n");
    EXPECT_NE(ErrorOf(map).find(map.string() + ":2: gantry.min_speed_mps: expected a map"),
              std::string::npos)
        << ErrorOf(map);
    const auto positive = dir.Write("d.yaml", "range:\n  sd_m: -1\n");
    EXPECT_NE(ErrorOf(positive).find(positive.string() + ":2: range.sd_m: expected a number > 0"),
              std::string::npos)
        << ErrorOf(positive);
}

}  // namespace
}  // namespace sistr::diagnose
