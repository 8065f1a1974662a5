#pragma once
// Running the real `sistr` binary from tests, and checking what it wrote with the shared,
// independent recording checker (../shared/tools/check-recording.py).
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "child_process.hpp"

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

// The checker's one line; status 0 when the directory is a recording per the spec.
CommandResult CheckRecording(const std::filesystem::path& dir, bool need_scans = false);

std::filesystem::path ExamplePath(const std::string& name);  // experiments/examples/NAME
// ../shared/examples/independent/NAME: recordings written by an independent implementation.
std::filesystem::path IndependentExample(const std::string& name);

// recording.json's "run" object, as text of its field `key`.
std::string RunField(const std::filesystem::path& recording_dir, const std::string& key);

std::size_t GantryRows(const std::filesystem::path& recording_dir);

// A file's whole content; empty when it cannot be read.
std::string ReadText(const std::filesystem::path& file);

// Width and height from a PNG's IHDR chunk; (0, 0) when the file is not a PNG.
std::pair<int, int> PngSize(const std::filesystem::path& file);

// A TCP port on 127.0.0.1 with nothing listening (bound, then closed).
int ClosedPort();

}  // namespace sistr::testing
