#pragma once
// sistr diagnose on a recording without a scene (issue 22, the public LMS logs): nothing predicts
// its ranges, so the reference is the recording itself. Its consistent map (sistr::mapping) fixes
// the sensor's motion from the scans; the odometry (gantry.csv enc_*) is compared with it pair by
// pair (odometry_calibration.hpp), and the two effects that comparison can show are fitted:
// pose_latency (the scans' stamps against the odometry's) and mount_misalignment (its yaw).
// Each is named only where it is identified (|estimate| at least kSignificance standard errors)
// and lowers BIC; the estimates are logged either way. The gantry channel of baseline and
// `after` is that comparison (n pairs, rms of the translation error).
#include "sistr/diagnose/diagnosis.hpp"

namespace sistr::diagnose {

// Throws sistr::Error when the recording's reference cannot be built: no scans, not planar (a
// 6-DOF rig without a scene), or too few pairs of scans within the odometry.
Diagnosis DiagnoseAgainstOwnMap(const recording::Recording& recording,
                                const DiagnoseOptions& options);

}  // namespace sistr::diagnose
