#pragma once
// Running the real `sistr` binary from tests, and checking what it wrote: with the project's own
// complete reader, and (conformance tests) with the independent recording checker of ../shared.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "child_process.hpp"
#include "shared_material.hpp"

namespace sistr::testing {

// Ten seconds of sweep from (1, 1, 2) along x: long enough to be cut short on the wall clock.
inline constexpr const char* kLongSweep = R"(name: long-sweep
kind: rig_sweep
path:
  start: {xyz: [1.0, 1.0, 2.0]}
  waypoints:
    - {xyz: [4.0, 1.0, 2.0], speed: 0.3}
)";

// `sistr ARGS...` to completion.
CommandResult RunSistr(const std::vector<std::string>& args);

// Empty when recording/'s reader takes the whole directory (recording.json, gantry.csv, the
// scene, scans.csv when `need_scans`), else its error, which names file, line and column.
std::string RecordingError(const std::filesystem::path& dir, bool need_scans = false);

// Conformance: ../shared/tools/check-recording.py's one line; status 0 when the directory is a
// recording per the spec. A test calling it starts with SISTR_SKIP_WITHOUT_SHARED(kChecker).
inline constexpr const char* kChecker = "tools/check-recording.py";
CommandResult CheckRecording(const std::filesystem::path& dir, bool need_scans = false);

std::filesystem::path ExamplePath(const std::string& name);  // experiments/examples/NAME
// tests/regression/NAME: small recordings `sistr run` made on the built-in emulators.
std::filesystem::path StoredLog(const std::string& name);
// `sistr run experiments/examples/characterisation_clear.yaml --out OUT --no-store` (0.5 s): the
// seed paper's clear-air characterisation, 500 scans of a sheet 3 m ahead, the nominal model.
CommandResult RecordClearCharacterisation(const std::filesystem::path& out);
// ../shared/examples/independent/NAME: recordings written by an independent implementation
// (conformance tests only: SISTR_SKIP_WITHOUT_SHARED first).
std::filesystem::path IndependentExample(const std::string& name);

// recording.json's "run" object, as text of its field `key`.
std::string RunField(const std::filesystem::path& recording_dir, const std::string& key);

std::size_t GantryRows(const std::filesystem::path& recording_dir);

// A file's whole content; empty when it cannot be read.
std::string ReadText(const std::filesystem::path& file);

// Width and height from a PNG's IHDR chunk; (0, 0) when the file is not a PNG.
std::pair<int, int> PngSize(const std::filesystem::path& file);

// An experiment file: the seed paper's characterisation sheet 3 m ahead, 20 scans, held
// `hold_s` at the start (experiments/scenes/characterisation_sheet.json), named "sheet".
std::string SheetExperimentYaml(double hold_s);

// The console's `console: http://HOST:PORT/?token=T` line among a run's first 20 lines of
// stdout (10 s each at most); nullopt when it does not come.
struct ConsoleLine {
    int port = 0;
    std::string token;
    std::string host;
};
std::optional<ConsoleLine> ReadConsoleLine(ChildProcess& run);

// A TCP port on 127.0.0.1 with nothing listening (bound, then closed).
int ClosedPort();

}  // namespace sistr::testing
