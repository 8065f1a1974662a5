#pragma once
// A recording (spec section 3) as the mapper's input: the encoder poses of gantry.csv as the
// pose measurements y_t (never the commanded poses, which the rig may not have followed, never
// the scene), each interpolated at its scan's timestamp (spec section 2), and every return as a
// point in the scan plane. Also the noise the seed paper added to the positions (its Fig. 2).
#include <cstdint>
#include <string>
#include <vector>

#include "sistr/core/gantry_sample.hpp"
#include "sistr/mapping/mapping.hpp"
#include "sistr/recording/recording.hpp"

namespace sistr::mapping {

struct RecordingMappingInput {
    MappingInput input;
    MappingDof dof = MappingDof::kSixDof;  // planar when the scan plane and the carriage stay level
    std::vector<std::string> warnings;     // scans outside or in gaps of gantry.csv
};

// Throws sistr::Error when the recording has no scans. Yaw is unwrapped before interpolating
// (a turning robot crosses +-pi; on the rig this changes nothing).
RecordingMappingInput MappingInputFromRecording(const recording::Recording& recording);

// The carriage's encoder poses at the given times, yaw unwrapped (the mapper's y_t).
std::vector<Pose> EncoderPosesAt(const std::vector<GantrySample>& gantry,
                                 const std::vector<double>& t);

// Adds Gaussian noise to enc_x, enc_y, enc_z of every sample: a first-order Gauss-Markov process
// per axis with standard deviation sigma_m (m) and correlation time tau_s (s; 0: independent per
// sample), seeded. A rotorcraft's GPS/INS position wanders rather than jitters: tau_s > 0 is the
// premise of eq. 2 (differential measurements more accurate than absolute ones).
void AddPositionNoise(std::vector<GantrySample>& gantry, double sigma_m, double tau_s,
                      std::uint64_t seed);

}  // namespace sistr::mapping
