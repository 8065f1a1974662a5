// sistr import DIR, sistr export RUN --out DIR, sistr runs: the native store (SQLite) and the
// interchange directory of the recording spec. The store is --store PATH, else $SISTR_STORE,
// else runs.sqlite in the current directory.
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "commands.hpp"
#include "run_source.hpp"
#include "sistr/core/error.hpp"
#include "sistr/store/interchange.hpp"
#include "sistr/store/run_store.hpp"

namespace sistr::cli {
namespace {

constexpr const char* kStoreHelp =
    "Store file (default: $SISTR_STORE, else runs.sqlite in the current directory)";

}  // namespace

Command AddImportCommand(CLI::App& app) {
    auto* command = app.add_subcommand(
        "import", "Validate a recording directory, then store it as a new run; prints its id");
    struct Arguments {
        std::string dir;
        std::string store;
    };
    auto args = std::make_shared<Arguments>();
    command->add_option("DIR", args->dir, "Recording directory")
        ->required()
        ->check(CLI::ExistingDirectory);
    command->add_option("--store", args->store, kStoreHelp);
    return {command, [args]() {
                // Validated before the store is opened: a bad directory creates no store.
                const store::LoadedRecording recording = store::LoadRecording(args->dir);
                store::RunStore runs(StorePath(args->store));
                std::cout << store::StoreRecording(runs, recording) << '\n';
                return kExitOk;
            }};
}

Command AddExportCommand(CLI::App& app) {
    auto* command = app.add_subcommand("export", "Write a stored run as a recording directory");
    struct Arguments {
        std::string run;
        std::string out;
        std::string store;
    };
    auto args = std::make_shared<Arguments>();
    command->add_option("RUN", args->run, "Run id or name (the newest run of that name)")
        ->required();
    command->add_option("--out", args->out, "Recording directory to write")->required();
    command->add_option("--store", args->store, kStoreHelp);
    return {command, [args]() {
                const store::RunStore runs(StorePath(args->store), store::OpenMode::kExistingOnly);
                PrintStoreNotes(runs);
                const auto run = runs.FindRun(args->run);
                if (!run)
                    throw Error(runs.File().string() + ": no run '" + args->run +
                                "' (sistr runs lists them)");
                store::ExportRun(runs, *run, args->out);
                return kExitOk;
            }};
}

Command AddRunsCommand(CLI::App& app) {
    auto* command = app.add_subcommand("runs", "List the runs in the store");
    auto store_option = std::make_shared<std::string>();
    command->add_option("--store", *store_option, kStoreHelp);
    return {command, [store_option]() {
                const store::RunStore runs(StorePath(*store_option),
                                           store::OpenMode::kExistingOnly);
                PrintStoreNotes(runs);
                std::printf("%6s  %-36s  %-12s  %-20s  %9s  %8s  %6s\n", "id", "name", "status",
                            "started", "gantry", "scans", "events");
                for (const store::RunSummary& r : runs.ListRuns()) {
                    std::printf("%6lld  %-36s  %-12s  %-20s  %9zu  %8zu  %6zu\n",
                                static_cast<long long>(r.id), r.name.c_str(), r.status.c_str(),
                                r.started_utc.c_str(), r.gantry_samples, r.scans, r.events);
                }
                return kExitOk;
            }};
}

Command AddMergeCommand(CLI::App& app) {
    auto* command = app.add_subcommand(
        "merge", "Join the stores of a campaign's shards (sistr run --shard K/N) into one");
    struct Arguments {
        std::vector<std::string> sources;
        std::string store;
    };
    auto args = std::make_shared<Arguments>();
    command
        ->add_option("SHARD_STORE", args->sources,
                     "Store files to merge (a directory: its runs.sqlite)")
        ->required();
    command->add_option("--store", args->store,
                        "Store to merge into (default: $SISTR_STORE, else runs.sqlite here)");
    return {command, [args]() {
                store::RunStore target(StorePath(args->store));
                for (std::filesystem::path source : args->sources) {
                    if (std::filesystem::is_directory(source)) source /= "runs.sqlite";
                    // Each shard in its own transaction: a bad one is named and the ones before it
                    // stay.
                    for (const store::MergedRun& run : target.MergeFrom(source)) {
                        std::printf("%s run %lld '%s' %s %lld\n", source.c_str(),
                                    static_cast<long long>(run.source_id), run.name.c_str(),
                                    run.already_present ? "already present as" : "merged as",
                                    static_cast<long long>(run.id));
                    }
                }
                return kExitOk;
            }};
}

}  // namespace sistr::cli
