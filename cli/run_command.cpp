// sistr run FILE --out DIR: fly an experiment on the rig (the built-in emulator unless the file
// or --rig names a real one) and write its recording and report.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "commands.hpp"
#include "console_session.hpp"
#include "progress_display.hpp"
#include "run_source.hpp"
#include "signals.hpp"
#include "sistr/core/error.hpp"
#include "sistr/experiments/campaign.hpp"
#include "sistr/experiments/experiment.hpp"
#include "sistr/experiments/run_experiment.hpp"
#include "sistr/recording/json_fields.hpp"
#include "sistr/reports/campaign_report.hpp"
#include "sistr/reports/report.hpp"
#include "sistr/reports/tracking_report.hpp"

namespace sistr::cli {
namespace {

struct RunArguments {
    std::string file;
    std::string out;
    std::string rig;  // HOST:PORT
    int unit_id = -1;
    std::string clock;
    double rate_hz = 0.0;
    bool clip = false;
    std::string shard;  // K/N
    std::string store;  // the native store; default: runs.sqlite beside the recording(s)
    bool no_store = false;
    std::optional<int> console_port;         // --console [PORT]: serve the operator's console
    std::string console_bind = "127.0.0.1";  // --console-bind ADDR
    double console_linger_s = 0.0;           // --console-linger SECONDS
};

std::optional<ConsoleOptions> ConsoleOptionsOf(const RunArguments& args) {
    if (!args.console_port) return std::nullopt;
    return ConsoleOptions{*args.console_port, args.console_bind, args.console_linger_s};
}

// --store, else $SISTR_STORE, else runs.sqlite in the folder that holds the recording(s).
std::filesystem::path StoreFile(const RunArguments& args, const std::filesystem::path& beside) {
    if (args.no_store) return {};
    return StorePath(args.store, beside.empty() ? std::filesystem::path(".") : beside);
}

// --rig HOST:PORT overrides the file: a real rig, on the wall clock.
void ApplyOverrides(const RunArguments& args, experiments::Experiment& e) {
    if (!args.rig.empty()) {
        const auto colon = args.rig.rfind(':');
        if (colon == std::string::npos)
            throw Error("--rig: expected HOST:PORT, got '" + args.rig + "'");
        rig::RigEndpoint endpoint = e.rig.endpoint.value_or(rig::RigEndpoint{});
        endpoint.host = args.rig.substr(0, colon);
        try {
            endpoint.port = std::stoi(args.rig.substr(colon + 1));
        } catch (const std::exception&) {
            throw Error("--rig: the port in '" + args.rig + "' is not a number");
        }
        e.rig.endpoint = endpoint;
        e.rig.controller.clock = rig::ClockMode::kWall;
        e.rig.controller.stepped_drives = false;
    }
    if (args.unit_id >= 0) {
        if (!e.rig.endpoint) throw Error("--unit-id needs a real rig (--rig HOST:PORT)");
        e.rig.endpoint->unit_id = args.unit_id;
    }
    if (!args.clock.empty()) {
        e.rig.controller.clock =
            args.clock == "wall" ? rig::ClockMode::kWall : rig::ClockMode::kAccelerated;
        if (e.rig.endpoint && e.rig.controller.clock == rig::ClockMode::kAccelerated) {
            throw Error("--clock accelerated: a real rig runs on the wall clock only");
        }
    }
    if (args.rate_hz > 0.0) e.rig.controller.rate_hz = args.rate_hz;
    if (args.clip) e.mapping.clip = true;
}

int ExitCodeFor(rig::RunStatus status) {
    switch (status) {
        case rig::RunStatus::kCompleted:
            return kExitOk;
        case rig::RunStatus::kInterrupted:
            return kExitInterrupted;
        default:
            return kExitIncomplete;
    }
}

// `console` (may be null) watches the run and must outlive it.
int RunOne(const experiments::Experiment& experiment, const std::filesystem::path& out,
           const std::filesystem::path& store_file, ConsoleSession* console) {
    experiments::RunOptions options;
    options.out_dir = out;
    options.store_file = store_file;
    options.stop_requested = &StopRequested();
    ProgressDisplay progress(stdout);
    options.log = [](const std::string& line) { std::cout << line << '\n' << std::flush; };
    options.progress = [&progress](double done_s, double total_s) {
        progress.Update(done_s, total_s);
    };
    if (console) console->Attach(options);
    const experiments::RunResult result = experiments::RunExperiment(experiment, options);
    if (console) console->Finished(result);
    progress.Finish();
    if (result.recording_dir.empty()) {
        std::cout << "no recording written: nothing was received from the rig\n";
    } else {
        std::cout << "recording: " << result.recording_dir.string() << " (" << result.outcome.cycles
                  << " gantry samples, " << result.sensor.scans_recorded << " scans, "
                  << rig::RunStatusName(result.outcome.status) << ")\n";
    }
    if (result.outcome.status != rig::RunStatus::kCompleted)
        std::cerr << "sistr: " << result.outcome.message << '\n';
    if (!result.recording_problem.empty()) {
        std::cerr << "sistr: " << result.recording_problem << '\n';
        return kExitIncomplete;
    }
    if (!result.store_problem.empty()) {
        // The directory may be whole, but the run's copy in the store is not.
        std::cerr << "sistr: store: " << result.store_problem << '\n';
        return kExitIncomplete;
    }
    // After a failed write the disk is likely full: no report, the recorded data stays as it is.
    if (result.outcome.cycles >= 2 && result.outcome.status != rig::RunStatus::kRecordingFailed) {
        const auto report_dir = result.recording_dir / "report";
        const reports::TrackingReport report = reports::ComputeTrackingReport(result.recording_dir);
        reports::WriteTrackingReport(report, report_dir);
        std::cout << reports::FormatTrackingSummary(report);
        // The run's page too: tracking, ranges, conditions (what `sistr report` writes).
        reports::WriteReport({result.recording_dir}, report_dir);
        std::cout << "report: " << (report_dir / "report.html").string() << " (summary in "
                  << (report_dir / "summary.txt").string() << ")\n";
        if (console) console->ReportWritten();
    }
    return ExitCodeFor(result.outcome.status);
}

// Every run of the campaign this shard owns, each into OUT/<run name>/, and OUT/campaign.json
// listing them with their conditions and outcome. A stop (Ctrl-C, or the console's Stop or
// E-stop) ends the run in flight and starts no other.
int RunCampaign(const RunArguments& args) {
    const experiments::Campaign campaign = experiments::LoadCampaign(args.file);
    const experiments::Shard shard =
        args.shard.empty() ? experiments::Shard{} : experiments::Shard::Parse(args.shard);
    const std::filesystem::path out = args.out;
    std::filesystem::create_directories(out);
    nlohmann::ordered_json index;
    index["campaign"] = campaign.name;
    index["file"] = campaign.file.string();
    index["shard"] = std::to_string(shard.index) + "/" + std::to_string(shard.count);
    index["runs"] = nlohmann::ordered_json::array();
    std::optional<ConsoleSession> console;
    if (const auto options = ConsoleOptionsOf(args))
        console.emplace(*options, campaign, shard, out);
    int worst = kExitOk;
    for (std::size_t i = 0; i < campaign.runs.size(); ++i) {
        if (!shard.Owns(i)) continue;
        // The console's E-stop between two runs asks for no Ctrl-C stop, and ends the campaign.
        if (StopRequested() || (console && console->OperatorStopped())) break;
        experiments::Experiment experiment = campaign.runs[i].experiment;
        ApplyOverrides(args, experiment);
        std::cout << "=== " << campaign.runs[i].name << " (" << i + 1 << " of "
                  << campaign.runs.size() << "): " << campaign.runs[i].conditions << '\n';
        if (console) console->BeginCampaignRun(i, experiment);
        const int code = RunOne(experiment, out / campaign.runs[i].name, StoreFile(args, out),
                                console ? &*console : nullptr);
        worst = std::max(worst, code);
        nlohmann::ordered_json entry{{"name", campaign.runs[i].name},
                                     {"conditions", campaign.runs[i].conditions},
                                     {"swept", nlohmann::ordered_json::object()}};
        for (const auto& [key, value] : campaign.runs[i].swept) entry["swept"][key] = value;
        if (campaign.runs[i].seed) entry["seed"] = *campaign.runs[i].seed;
        entry["repeat"] = campaign.runs[i].repeat;
        entry["recording"] = campaign.runs[i].name;
        entry["exit_status"] = code;
        index["runs"].push_back(entry);
        recording::WriteJsonFile(out / "campaign.json", index);
        if (code == kExitInterrupted || (console && console->OperatorStopped())) break;
    }
    recording::WriteJsonFile(out / "campaign.json", index);
    std::cout << "campaign " << campaign.name << ": " << index["runs"].size() << " runs in "
              << out.string() << " (index: " << (out / "campaign.json").string() << ")\n";
    bool has_page = false;
    try {
        // The campaign's answer: its swept value against the middle beams' statistics.
        PrintCampaignStatistics(reports::WriteCampaignReport(out, out / "report"));
        std::cout << "campaign report: "
                  << (out / "report" / reports::CampaignReportFiles{}.html).string() << '\n';
        has_page = true;
    } catch (const Error& e) {
        // The runs are recorded and their exit statuses stand; a campaign without a completed
        // run with scans (gantry only, or every run failed) has no page, and the user is told.
        std::cerr << "sistr: no campaign report: " << e.what() << '\n';
    }
    if (console) {
        console->EndCampaign(has_page);
        console->Linger();
    }
    return worst;
}

}  // namespace

Command AddRunCommand(CLI::App& app) {
    auto* command = app.add_subcommand("run", "Run an experiment and record it");
    auto args = std::make_shared<RunArguments>();
    command->add_option("FILE", args->file, "Experiment or campaign YAML file")
        ->required()
        ->check(CLI::ExistingFile);
    command
        ->add_option("--out", args->out,
                     "Recording directory to write (a campaign: one per run below it)")
        ->required();
    command->add_option(
        "--rig", args->rig,
        "A real rig's Modbus TCP address HOST:PORT (default: the built-in emulator)");
    command->add_option("--unit-id", args->unit_id, "Modbus unit id of the real rig")
        ->check(CLI::Range(0, 247));
    command->add_option("--clock", args->clock, "wall or accelerated (emulator only)")
        ->check(CLI::IsMember({"wall", "accelerated"}));
    command->add_option("--rate", args->rate_hz, "Control loop rate, Hz")
        ->check(CLI::Range(1.0, 2000.0));
    command->add_flag("--clip", args->clip,
                      "Clip the trajectory to the rig's limits instead of refusing it");
    command->add_option("--store", args->store,
                        "Native store to record into as well (default: $SISTR_STORE, else "
                        "runs.sqlite beside the recording)");
    command->add_flag("--no-store", args->no_store, "Write the recording directory only");
    auto* console_option = command
                               ->add_option("--console", args->console_port,
                                            "Serve the operator's console on 127.0.0.1:PORT (or "
                                            "--console-bind) while the run flies "
                                            "(no PORT or 0: a free port; docs/console.md)")
                               ->expected(0, 1)
                               ->default_str("0")
                               ->check(CLI::Range(0, 65535));
    command
        ->add_option("--console-bind", args->console_bind,
                     "The IPv4 address the console listens on (default 127.0.0.1, this machine "
                     "only: anyone who reaches it and has the token can stop the rig)")
        ->check(CLI::ValidIPV4)
        ->needs(console_option);
    command
        ->add_option("--console-linger", args->console_linger_s,
                     "Keep the console serving this many seconds after the end, so its report "
                     "links can still be opened (Ctrl-C ends it sooner)")
        ->check(CLI::Range(0.0, 86400.0))
        ->needs(console_option);
    command->add_option("--shard", args->shard,
                        "Run only the K-th of N disjoint parts of a campaign (K/N)");
    return {command, [args]() {
                InstallStopHandlers();
                if (experiments::IsCampaignFile(args->file)) return RunCampaign(*args);
                if (!args->shard.empty())
                    throw Error("--shard: " + args->file + " is an experiment, not a campaign");
                experiments::Experiment experiment = experiments::LoadExperiment(args->file);
                ApplyOverrides(*args, experiment);
                const std::filesystem::path out = args->out;
                std::optional<ConsoleSession> console;
                if (const auto options = ConsoleOptionsOf(*args))
                    console.emplace(*options, experiment);
                const int code = RunOne(
                    experiment, out, StoreFile(*args, std::filesystem::absolute(out).parent_path()),
                    console ? &*console : nullptr);
                if (console) console->Linger();
                return code;
            }};
}

}  // namespace sistr::cli
