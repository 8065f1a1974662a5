#pragma once
// What the console's page draws of a live scan: the scan placed at the carriage's encoder pose
// (landing::ScanGeometry, spec section 1) and judged by the seed paper's per-scan flatness check
// (Fig. 8, landing::CheckScanFlatness), the same check `sistr lz` applies to a recording.
#include "sistr/console/console_server.hpp"
#include "sistr/recording/sensor_info.hpp"

namespace sistr::cli {

// A describer for scans of `sensor` (fov, resolution, units and mount), with the flatness check's
// defaults (rotor radius 1 m: the SR100's 2 m rotor).
console::ScanDescriber MakeScanDescriber(const recording::SensorInfo& sensor);

}  // namespace sistr::cli
