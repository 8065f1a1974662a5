// sistr_wander_flight: the tests' wandering-encoder flights by hand (docs/mapping.md, "Proof
// against wandering encoders"), for looking at a flight or scoring a mapper on one.
//   sistr_wander_flight make OUT [--seed N] [--floor boxes|open] [--layout N] [--duration S]
//                                [--no-scene]
//   sistr_wander_flight score OUT POSES.csv
// `make` writes OUT/recording and OUT/truth_poses.csv; `score` prints the centred RMS of the
// raw encoders, the commanded path and POSES.csv (sistr map's) against the truth.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <map>

#include "sistr/core/error.hpp"
#include "wander_flight.hpp"
#include "wander_score.hpp"

int main(int argc, char** argv) {
    using namespace sistr::testing;
    CLI::App app("The tests' wandering-encoder flights: make one, or score poses against it");
    app.require_subcommand(1);
    std::string out, poses;
    WanderFlightSpec spec;
    FlightFloor floor = FlightFloor::kBoxes;
    bool no_scene = false;
    auto* make = app.add_subcommand("make", "Write OUT/recording and OUT/truth_poses.csv");
    make->add_option("OUT", out, "Directory to write")->required();
    make->add_option("--seed", spec.seed, "Path, wander, deviation and noise seed");
    make->add_option("--floor", floor, "boxes or open")
        ->transform(CLI::CheckedTransformer(
            std::map<std::string, FlightFloor>{{"boxes", FlightFloor::kBoxes},
                                               {"open", FlightFloor::kOpen},
                                               {"pad", FlightFloor::kPad}}));
    make->add_option("--layout", spec.layout_seed, "Seed of the boxes' layout");
    make->add_option("--duration", spec.min_duration_s, "Shortest path, s (passes are whole)");
    make->add_flag("--no-scene", no_scene, "Leave the scene out of the recording (field style)");
    auto* score = app.add_subcommand("score", "Centred RMS of raw, cmd and POSES against truth");
    score->add_option("OUT", out, "A directory `make` wrote")->required();
    score->add_option("POSES", poses, "poses.csv of `sistr map OUT/recording`")->required();
    CLI11_PARSE(app, argc, argv);
    try {
        if (make->parsed()) {
            spec.floor = floor;
            spec.scene_in_recording = !no_scene;
            const WanderFlight flight = GenerateWanderFlight(spec, out);
            std::printf(
                "%s: %zu scans, %zu gantry samples, %.1f s, %d passes along x, %d along y\n",
                flight.recording_dir.c_str(), flight.scans, flight.gantry_samples,
                flight.duration_s, flight.passes_along_x, flight.passes_along_y);
        } else {
            const std::filesystem::path dir(out);
            std::cout << ScoreTable(out,
                                    ScoreFlight(dir / "recording", dir / "truth_poses.csv", poses));
        }
    } catch (const sistr::Error& e) {
        std::cerr << "error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
