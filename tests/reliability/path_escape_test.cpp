// No input file can make sistr write outside the output directory it was given. Each case puts
// its inputs in a sandbox, runs the real binary with --out (and --store) inside it, and lists
// every file in the sandbox afterwards: nothing may appear outside out/.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "cli_support.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

namespace fs = std::filesystem;

// Every path below `root`, relative to it.
std::set<std::string> Tree(const fs::path& root) {
    std::set<std::string> paths;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
        paths.insert(fs::relative(entry.path(), root).string());
    }
    return paths;
}

// What appeared in the sandbox (the parent of `inputs`) outside `out`, and outside the
// sandbox next to it.
struct Escapes {
    std::set<std::string> inside_sandbox;
    bool beside_sandbox = false;
};

class Sandbox {
  public:
    Sandbox() : dir_("escape") { fs::create_directories(Root()); }
    fs::path Root() const { return dir_ / "sandbox"; }
    fs::path Out() const { return Root() / "out"; }
    fs::path Write(const std::string& name, const std::string& text) const {
        const fs::path file = Root() / "in" / name;
        fs::create_directories(file.parent_path());
        std::ofstream(file) << text;
        return file;
    }
    void Snapshot() { before_ = Tree(dir_.Path()); }
    // Files that appeared outside out/ since Snapshot().
    std::set<std::string> Escaped() const {
        std::set<std::string> escaped;
        for (const std::string& p : Tree(dir_.Path())) {
            if (before_.count(p) != 0) continue;
            if (p == "sandbox/out" || p.rfind("sandbox/out/", 0) == 0) continue;
            escaped.insert(p);
        }
        return escaped;
    }

  private:
    TempDir dir_;
    std::set<std::string> before_;
};

std::string Joined(const std::set<std::string>& paths) {
    std::string s;
    for (const auto& p : paths) s += p + "\n";
    return s;
}

// A two-second hold: quick on the accelerated clock.
std::string Experiment(const std::string& name) {
    return "name: '" + name + R"('
kind: rig_sweep
scans: 5
path:
  start: {xyz: [1.5, 2.7, 1.0]}
  hold_s: 0.2
  waypoints: []
)";
}

TEST(PathEscape, AnExperimentNamedWithDotsAndSlashesRecordsOnlyIntoItsOutputDirectory) {
    for (const std::string name : {"../../escaped", "a/b/../../../escaped", "/tmp/escaped", ".."}) {
        Sandbox box;
        const fs::path file = box.Write("e.yaml", Experiment(name));
        box.Snapshot();
        const CommandResult run = RunSistr({"run", file.string(), "--out", box.Out().string(),
                                            "--store", (box.Out() / "runs.sqlite").string()});
        EXPECT_EQ(run.status, 0) << name << "\n" << run.out << run.err;
        EXPECT_EQ(box.Escaped(), std::set<std::string>{}) << name << ":\n" << Joined(box.Escaped());
        // The report's files carry the name too.
        const CommandResult report =
            RunSistr({"report", box.Out().string(), "--out", (box.Out() / "r2").string()});
        EXPECT_EQ(report.status, 0) << report.out << report.err;
        EXPECT_EQ(box.Escaped(), std::set<std::string>{}) << name << ":\n" << Joined(box.Escaped());
    }
}

TEST(PathEscape, ACampaignWhoseNameIsNotAPlainFolderNameIsRefusedBeforeAnythingIsWritten) {
    for (const std::string name : {"../escaped", "a/b", ".hidden", "..", "/tmp/escaped"}) {
        Sandbox box;
        box.Write("base.yaml", Experiment("base"));
        const fs::path file =
            box.Write("c.yaml", "campaign: '" + name + "'\nexperiment: base.yaml\nseeds: [1, 2]\n");
        box.Snapshot();
        const CommandResult run = RunSistr({"run", file.string(), "--out", box.Out().string(),
                                            "--store", (box.Out() / "runs.sqlite").string()});
        EXPECT_EQ(run.status, 1) << name << "\n" << run.out << run.err;
        EXPECT_NE(run.err.find("c.yaml"), std::string::npos) << run.err;
        EXPECT_NE(run.err.find("not a plain folder name"), std::string::npos) << run.err;
        EXPECT_EQ(box.Escaped(), std::set<std::string>{}) << name << ":\n" << Joined(box.Escaped());
        EXPECT_FALSE(fs::exists(box.Out())) << name;
    }
}

// A recording to tamper with: the run's own, moved into in/.
fs::path RecordInto(Sandbox& box) {
    const fs::path file = box.Write("e.yaml", Experiment("plain"));
    const fs::path recording = box.Root() / "in" / "rec";
    const CommandResult run =
        RunSistr({"run", file.string(), "--out", recording.string(), "--no-store"});
    EXPECT_EQ(run.status, 0) << run.out << run.err;
    return recording;
}

void SetField(const fs::path& recording, const std::string& from, const std::string& to) {
    std::ifstream in(recording / "recording.json");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(recording / "recording.json", std::ios::trunc) << text;
}

TEST(PathEscape, ARecordingWhoseFilesPointOutsideItIsRefusedByImport) {
    for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
             {"\"scene\": \"scene.json\"", "\"scene\": \"../x.json\""},
             {"\"scene\": \"scene.json\"", "\"scene\": \"/etc/hostname\""},
             {"\"experiment\": \"experiment.yaml\"", "\"experiment\": \"../../x.yaml\""}}) {
        Sandbox box;
        const fs::path recording = RecordInto(box);
        SetField(recording, from, to);
        std::ofstream(box.Root() / "in" / "x.json") << "{}";  // something to find there
        box.Snapshot();
        const fs::path store = box.Out() / "runs.sqlite";
        const CommandResult import =
            RunSistr({"import", recording.string(), "--store", store.string()});
        EXPECT_EQ(import.status, 1) << to << "\n" << import.out << import.err;
        EXPECT_NE(import.err.find("recording.json"), std::string::npos) << import.err;
        // The report reads no scene: it may run, but writes into its --out only.
        RunSistr({"report", recording.string(), "--out", (box.Out() / "report").string()});
        EXPECT_EQ(box.Escaped(), std::set<std::string>{}) << to << ":\n" << Joined(box.Escaped());
    }
}

}  // namespace
}  // namespace sistr::testing
