#pragma once
// How far a flight's pose sources are from its truth (wander_flight.hpp), per scan: the raw
// encoders (enc_* interpolated at the scan times), the commanded path (cmd_* likewise) and the
// poses `sistr map` wrote (poses.csv). The figure is the centred RMS, the error minus its mean
// over the run: a constant offset of the whole map is not an error of its shape. Metres and
// radians; angle errors wrapped to (-pi, pi].
#include <filesystem>
#include <string>
#include <vector>

#include "sistr/core/gantry_sample.hpp"
#include "sistr/core/pose.hpp"

namespace sistr::testing {

struct CentredRms {
    double values[kAxisCount] = {};  // x, y, z, roll, pitch, yaw
    double operator[](Axis axis) const { return values[Index(axis)]; }
};

// Throws sistr::Error when the two differ in length or are empty.
CentredRms CentredRmsError(const std::vector<Pose>& estimate, const std::vector<Pose>& truth);

enum class GantryColumns { kEncoder, kCommanded };
// The chosen poses of gantry.csv, linearly interpolated per component at each time (held
// outside the samples' span). Written here, not taken from the mapper, so the score does not
// rest on the code it scores.
std::vector<Pose> GantryPosesAt(const std::vector<GantrySample>& gantry,
                                const std::vector<double>& t, GantryColumns columns);

struct FlightScore {
    std::size_t scans = 0;
    CentredRms raw, commanded, mapped;
};

// Reads the truth (truth_poses.csv), the recording's gantry.csv and the mapped poses.csv;
// throws sistr::Error when poses.csv's times are not the truth's.
FlightScore ScoreFlight(const std::filesystem::path& recording_dir,
                        const std::filesystem::path& truth_poses,
                        const std::filesystem::path& mapped_poses);

// A table of y, z (mm) and roll, pitch (mrad) for raw, cmd and mapped, titled.
std::string ScoreTable(const std::string& title, const FlightScore& score);

}  // namespace sistr::testing
