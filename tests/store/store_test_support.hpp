#pragma once
// Recordings for the store's tests: the project's stored rig logs and the shared independent
// examples (conformance tests only) copied to a temporary directory, and recordings written by
// the project's own writers from a seeded generator.
#include <filesystem>
#include <string>

namespace sistr::testing {

// Copies ../shared/examples/independent/NAME into `dir` and returns the copy; a conformance
// test skips first where ../shared is absent (shared_material.hpp).
std::filesystem::path CopyIndependentRecording(const std::string& name,
                                               const std::filesystem::path& dir);

// Copies tests/regression/NAME (a recording `sistr run` made on the built-in emulators) into
// `dir` and returns the copy.
std::filesystem::path CopyStoredLog(const std::string& name, const std::filesystem::path& dir);

// Writes a recording with recording/'s writers: recording.json with unknown keys (top level,
// run, sensor), scene.json, experiment.yaml, `gantry_rows` gantry samples and `scans` scans of
// 361 beams, values from a generator seeded with `seed` (including -0.0 and a subnormal).
std::filesystem::path WriteProjectRecording(const std::filesystem::path& dir, unsigned seed,
                                            int gantry_rows = 200, int scans = 50);

std::string FileBytes(const std::filesystem::path& file);

// recording.json's text for a run written directly by a RunWriter (no scene).
std::string MinimalMetadataJson(const std::string& name);

}  // namespace sistr::testing
