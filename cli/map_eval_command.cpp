// sistr map-eval RECORDING --reference FILE --json OUT: the relation metric of Kuemmerle et al.
// 2009 for the mapper's poses (or a given poses.csv) and for the recording's own encoder poses
// (odometry), on relations read from a .relations file or built from reference poses
// (docs/mapping.md, "Real data").
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "commands.hpp"
#include "map_options.hpp"
#include "run_source.hpp"
#include "sistr/core/error.hpp"
#include "sistr/mapping/map_result.hpp"
#include "sistr/mapping/mapping_evaluation.hpp"
#include "sistr/mapping/mapping_outputs.hpp"
#include "sistr/mapping/mapping_run.hpp"
#include "sistr/recording/json_fields.hpp"

namespace sistr::cli {
namespace {

using nlohmann::json;

// t,x,y,theta (carmen_poses.csv, docs/carmen.md) or t,x,y,z,roll,pitch,yaw (poses.csv).
void ReadReferencePoses(const std::filesystem::path& file, std::vector<double>& t,
                        std::vector<Pose>& poses) {
    std::ifstream in(file);
    if (!in) throw Error(file.string() + ": cannot open the reference");
    std::string header;
    std::getline(in, header);
    if (header == "t,x,y,z,roll,pitch,yaw") {
        in.close();
        mapping::ReadPosesCsv(file, t, poses);
        return;
    }
    if (header != "t,x,y,theta") {
        throw Error(file.string() + " line 1: header '" + header +
                    "', expected 't,x,y,theta', 't,x,y,z,roll,pitch,yaw' or a .relations file");
    }
    std::string line;
    for (std::size_t number = 2; std::getline(in, line); ++number) {
        if (line.empty()) continue;
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream fields(line);
        double v[4];
        if (!(fields >> v[0] >> v[1] >> v[2] >> v[3])) {
            throw Error(file.string() + " line " + std::to_string(number) +
                        ": expected 4 numbers t,x,y,theta");
        }
        t.push_back(v[0]);
        poses.push_back(Pose::FromXyzRpy(v[1], v[2], 0.0, 0.0, 0.0, v[3]));
    }
}

json ErrorJson(const mapping::RelationError& e) {
    return {{"relations", e.relations},
            {"abs_trans_m", {e.abs_trans_mean_m, e.abs_trans_sd_m}},
            {"sq_trans_m2", {e.sq_trans_mean_m2, e.sq_trans_sd_m2}},
            {"abs_rot_deg", {e.abs_rot_mean_deg, e.abs_rot_sd_deg}},
            {"sq_rot_deg2", {e.sq_rot_mean_deg2, e.sq_rot_sd_deg2}},
            {"abs_trans_max_m", e.abs_trans_max_m}};
}

}  // namespace

Command AddMapEvalCommand(CLI::App& app) {
    auto* command = app.add_subcommand(
        "map-eval",
        "Relation metric (Kuemmerle et al. 2009) of the mapped poses against a reference");
    struct Arguments {
        std::string run, store, reference, json_out, poses;
        double max_dt_s = 10.0;
        std::size_t sample_pairs = 20000;
        std::uint64_t seed = 1;
        MapOptions map;
    };
    auto args = std::make_shared<Arguments>();
    command->add_option("RECORDING", args->run, "Recording directory, or a run of the native store")
        ->required();
    command->add_option("--store", args->store,
                        "Store to find runs in (default: $SISTR_STORE, else runs.sqlite)");
    command
        ->add_option(
            "--reference", args->reference,
            "A .relations file (t1 t2 x y z roll pitch yaw), or reference poses: carmen_poses.csv "
            "(t,x,y,theta) or poses.csv")
        ->required();
    command->add_option("--json", args->json_out, "Write the metric here")->required();
    command->add_option("--poses", args->poses,
                        "Evaluate this poses.csv instead of running the mapper");
    command
        ->add_option(
            "--max-dt", args->max_dt_s,
            "With reference poses: relations between scans up to this far apart, s (default 10)")
        ->check(CLI::PositiveNumber);
    command->add_option("--sample-pairs", args->sample_pairs,
                        "With reference poses: pairs drawn for the spans up to 100 s and the whole "
                        "run (all when there are fewer; default 20000)");
    command->add_option("--seed", args->seed, "Seed of that sample (default 1)");
    AddMapOptions(*command, args->map);
    return {
        command, [args]() {
            RunSource source(args->run, args->store);
            json out = {{"format", "sistr-map-eval/1"},
                        {"recording", source.Dir().string()},
                        {"reference", args->reference},
                        {"metric",
                         "Kuemmerle et al. 2009: relative motion error per relation, mean and sd"}};
            std::vector<double> t;
            std::vector<Pose> estimate, odometry;
            if (!args->poses.empty()) {
                mapping::ReadPosesCsv(args->poses, t, estimate);
                const auto recording =
                    recording::ReadRecording(source.Dir(), {.read_scene = false});
                odometry = mapping::EncoderPosesAt(recording.gantry, t);
                out["estimate"] = args->poses;
            } else {
                const auto mapped =
                    mapping::MapRecording(source.Dir(), args->map.Overrides(), args->map.Noise());
                t = mapped.source.input.t;
                estimate = mapped.result.poses;
                odometry = mapped.source.input.measured;
                out["estimate"] = "sistr map";
                out["mapping"] = mapping::AlignmentSummaryJson(mapping::SummariseAlignment(mapped));
            }

            std::vector<std::pair<std::string, std::vector<mapping::Relation>>> sets;
            const std::filesystem::path reference = args->reference;
            if (reference.extension() == ".relations") {
                sets.emplace_back("relations_file", mapping::ReadRelations(reference));
            } else {
                std::vector<double> t_ref;
                std::vector<Pose> poses_ref;
                ReadReferencePoses(reference, t_ref, poses_ref);
                sets.emplace_back("one_step", mapping::RelationsFromPoses(t_ref, poses_ref, 0.0));
                sets.emplace_back("within_max_dt",
                                  mapping::RelationsFromPoses(t_ref, poses_ref, args->max_dt_s));
                // Longer spans, where drift shows: a seeded sample of the pairs.
                const double kInfinite = std::numeric_limits<double>::infinity();
                sets.emplace_back("within_100s",
                                  mapping::SampledRelations(t_ref, poses_ref, 0.0, 100.0,
                                                            args->sample_pairs, args->seed));
                sets.emplace_back("whole_run",
                                  mapping::SampledRelations(t_ref, poses_ref, 0.0, kInfinite,
                                                            args->sample_pairs, args->seed));
                out["max_dt_s"] = args->max_dt_s;
                out["sample"] = {{"pairs", args->sample_pairs}, {"seed", args->seed}};
            }
            json results = json::object();
            for (const auto& [name, relations] : sets) {
                const auto mapped_error = mapping::EvaluateRelations(relations, t, estimate);
                const auto odometry_error = mapping::EvaluateRelations(relations, t, odometry);
                results[name] = {{"estimate", ErrorJson(mapped_error)},
                                 {"odometry", ErrorJson(odometry_error)}};
                std::printf(
                    "%-15s %7zu relations: abs trans %.4f +- %.4f m, abs rot %.3f +- %.3f deg "
                    "(odometry %.4f m, %.3f deg)\n",
                    name.c_str(), relations.size(), mapped_error.abs_trans_mean_m,
                    mapped_error.abs_trans_sd_m, mapped_error.abs_rot_mean_deg,
                    mapped_error.abs_rot_sd_deg, odometry_error.abs_trans_mean_m,
                    odometry_error.abs_rot_mean_deg);
            }
            out["results"] = results;
            recording::WriteJsonFile(args->json_out, out);
            return kExitOk;
        }};
}

}  // namespace sistr::cli
