// `sistr check` and the errors `sistr run` gives before anything moves.
#include <gtest/gtest.h>

#include "cli_support.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

TEST(CliCheck, TheShippedExamplesAreFlyable) {
    for (const char* name : {"rig_sweep.yaml", "flight_urban.yaml"}) {
        const CommandResult check = RunSistr({"check", ExamplePath(name).string()});
        EXPECT_EQ(check.status, 0) << name << "\n" << check.out << check.err;
        EXPECT_NE(check.out.find("ok to fly"), std::string::npos) << check.out;
    }
}

TEST(CliCheck, ATrajectoryOutsideTheWorkspaceIsRefusedNamingTimeAndAxis) {
    const TempDir dir("check-reach");
    const auto file = dir.Write("far.yaml", R"(name: far
kind: rig_sweep
path:
  start: {xyz: [1.0, 1.0, 2.0]}
  waypoints:
    - {xyz: [1.0, 1.0, 6.5], speed: 0.3}
)");
    const CommandResult check = RunSistr({"check", file.string()});
    EXPECT_EQ(check.status, 1);
    EXPECT_NE(check.out.find("axis z"), std::string::npos) << check.out;
    EXPECT_NE(check.out.find("t="), std::string::npos) << check.out;

    // `run` refuses it before any motion and writes nothing.
    const CommandResult run = RunSistr({"run", file.string(), "--out", (dir / "rec").string()});
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.err.find("cannot be flown"), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "rec"));

    // ... unless clipping is asked for.
    EXPECT_EQ(RunSistr({"check", file.string()}).status, 1);
    const CommandResult clipped =
        RunSistr({"run", file.string(), "--out", (dir / "rec").string(), "--clip"});
    EXPECT_EQ(clipped.status, 0) << clipped.out << clipped.err;
    EXPECT_NE(clipped.out.find("clipped: "), std::string::npos) << clipped.out;
}

TEST(CliCheck, YamlErrorsNameFileLineAndKey) {
    const TempDir dir("check-yaml");
    const auto file = dir.Write("bad.yaml", "name: x\nkind: rig_sweep\nspeeed: 3\n");
    const CommandResult check = RunSistr({"check", file.string()});
    EXPECT_EQ(check.status, 1);
    EXPECT_NE(check.err.find(file.string() + ":3: speeed: unknown key"), std::string::npos)
        << check.err;
}

}  // namespace
}  // namespace sistr::testing
