#pragma once
// What the control loop hands the console each cycle: a copy, small and trivially copyable, so
// handing it over costs the loop one store into a ring (frame_queue.hpp).
#include "sistr/core/gantry_sample.hpp"

namespace sistr::console {

struct ConsoleFrame {
    GantrySample sample;   // the cycle as recorded: t (s on the run's clock), commanded, encoder
    double total_s = 0.0;  // the run's length (s), for progress
};

}  // namespace sistr::console
