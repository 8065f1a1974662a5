// sistr_bench_diagnose [RECORDING]: `sistr diagnose` on a long recording, with the time per
// stage, against the goal of a 10-minute recording (37.5 Hz x 361 beams, about 8 million ranges,
// plus 100 Hz gantry data) in under 60 s on the 2-core machine, all twelve effects tried (fitted
// even though the recording hides none).
// Default RECORDING: /tmp/diagnose-10min, made by
//   sistr run bench/data/diagnose_10min.yaml --out /tmp/diagnose-10min --no-store
#include <chrono>
#include <cstdio>
#include <string>

#include "sistr/core/error.hpp"
#include "sistr/diagnose/diagnosis.hpp"

int main(int argc, char** argv) {
    const std::string dir = argc > 1 ? argv[1] : "/tmp/diagnose-10min";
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
        std::printf("recording %s: %zu scans x %d beams = %zu ranges, %zu gantry samples\n",
                    dir.c_str(), recording.scans.Scans(), recording.scans.beams,
                    recording.scans.ranges.size(), recording.gantry.size());
        std::printf("  read and validate              %7.2f s\n", read_s);
        for (const auto& stage : d.timings)
            std::printf("  %-30s %7.2f s\n", stage.stage.c_str(), stage.seconds);
        std::printf(
            "  total                          %7.2f s (goal < 60 s: %s); mismatch %s, %zu "
            "effects\n",
            total_s, total_s < 60.0 ? "met" : "NOT met", d.mismatch ? "yes" : "no",
            d.effects.size());
        return total_s < 60.0 ? 0 : 1;
    } catch (const sistr::Error& e) {
        std::fprintf(stderr, "sistr_bench_diagnose: %s\n", e.what());
        return 2;
    }
}
