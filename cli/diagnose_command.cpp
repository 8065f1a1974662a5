// sistr diagnose RECORDING [--model NOMINAL.yaml] --json OUT.json [--report DIR]: where the
// recording departs from the nominal model, which effects of spec section 6 explain it, and what
// is left. Exit status 0 whenever the diagnosis completed, whatever it found.
#include <iostream>

#include "commands.hpp"
#include "run_source.hpp"
#include "sistr/diagnose/diagnosis.hpp"
#include "sistr/reports/diagnosis_report.hpp"

namespace sistr::cli {

Command AddDiagnoseCommand(CLI::App& app) {
    auto* command = app.add_subcommand("diagnose",
                                       "Find the physics the nominal model leaves out of a "
                                       "recording, model it, show the fit improve");
    struct Arguments {
        std::string run;
        std::string model;
        std::string json;
        std::string report;
        std::string store;
        bool verbose = false;
        bool try_all = false;
    };
    auto args = std::make_shared<Arguments>();
    command
        ->add_option("RECORDING", args->run,
                     "Recording directory, or a run of the native store (id or name)")
        ->required();
    command->add_option(
        "--model", args->model,
        "Nominal model file (default: the spec's, as in experiments/models/nominal.yaml)");
    command->add_option("--json", args->json, "Where to write the diagnosis (spec section 6)")
        ->required();
    command->add_option("--report", args->report, "Directory for the figures and the HTML report");
    command->add_option("--store", args->store,
                        "Store to find runs in (default: $SISTR_STORE, else runs.sqlite)");
    command->add_flag("--verbose", args->verbose, "Print each stage and candidate as it is tried");
    command->add_flag("--try-all-effects", args->try_all,
                      "Fit every effect even where no region departs from the nominal model");
    return {command, [args]() {
                diagnose::DiagnoseOptions options;
                if (!args->model.empty()) options.model = diagnose::LoadNominalModel(args->model);
                options.always_try_effects = args->try_all;
                if (args->verbose)
                    options.log = [](const std::string& line) { std::cerr << line << '\n'; };
                const RunSource source(args->run, args->store);
                const recording::Recording recording = recording::ReadRecording(source.Dir());
                const diagnose::Diagnosis diagnosis = diagnose::Diagnose(recording, options);
                diagnose::WriteDiagnosisJson(diagnosis, args->json);
                std::cout << diagnose::FormatDiagnosis(diagnosis);
                if (!args->report.empty()) {
                    const auto page = reports::WriteDiagnosisReport(
                        diagnosis, recording.metadata.name, args->report);
                    std::cout << "report: " << page.string() << '\n';
                }
                return kExitOk;
            }};
}

}  // namespace sistr::cli
