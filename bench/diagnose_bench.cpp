// sistr_bench_diagnose [RECORDING]: `sistr diagnose` on a long recording, with the time per
// stage, against the goal of a 10-minute recording (37.5 Hz x 361 beams, about 8 million ranges,
// plus 100 Hz gantry data) in under 20 s on one core (issue 22), all twelve effects tried (fitted
// even though the recording hides none). The process pins itself to the first core it may run
// on, so the time is one core's whatever the machine has.
// Default RECORDING: /tmp/diagnose-10min, made by
//   sistr run bench/data/diagnose_10min.yaml --out /tmp/diagnose-10min --no-store
#include <sched.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "sistr/core/error.hpp"
#include "sistr/diagnose/diagnosis.hpp"

namespace {

constexpr double kGoalS = 20.0;

// The first core of this process's affinity mask, or -1 when the mask cannot be read or set.
int PinToOneCore() {
    cpu_set_t allowed;
    if (sched_getaffinity(0, sizeof(allowed), &allowed) != 0) return -1;
    for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
        if (!CPU_ISSET(cpu, &allowed)) continue;
        cpu_set_t one;
        CPU_ZERO(&one);
        CPU_SET(cpu, &one);
        return sched_setaffinity(0, sizeof(one), &one) == 0 ? cpu : -1;
    }
    return -1;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string dir = argc > 1 ? argv[1] : "/tmp/diagnose-10min";
    const int core = PinToOneCore();
    if (core < 0) {
        std::fprintf(stderr, "sistr_bench_diagnose: cannot pin the process to one core\n");
        return 2;
    }
    try {
        const auto start = std::chrono::steady_clock::now();
        const sistr::recording::Recording recording = sistr::recording::ReadRecording(dir);
        const double read_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        sistr::diagnose::DiagnoseOptions options;
        options.always_try_effects = true;  // all twelve effects fitted, as the goal asks
        const sistr::diagnose::Diagnosis d = sistr::diagnose::Diagnose(recording, options);
        const double total_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        std::printf(
            "recording %s (on core %d alone): %zu scans x %d beams = %zu ranges, %zu gantry "
            "samples\n",
            dir.c_str(), core, recording.scans.Scans(), recording.scans.beams,
            recording.scans.ranges.size(), recording.gantry.size());
        std::printf("  read and validate              %7.2f s\n", read_s);
        for (const auto& stage : d.timings)
            std::printf("  %-30s %7.2f s\n", stage.stage.c_str(), stage.seconds);
        std::printf(
            "  total                          %7.2f s (goal < %.0f s on one core: %s); mismatch "
            "%s, %zu effects\n",
            total_s, kGoalS, total_s < kGoalS ? "met" : "NOT met", d.mismatch ? "yes" : "no",
            d.effects.size());
        return total_s < kGoalS ? 0 : 1;
    } catch (const sistr::Error& e) {
        std::fprintf(stderr, "sistr_bench_diagnose: %s\n", e.what());
        return 2;
    }
}
