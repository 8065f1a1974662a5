// sistr: the SISTR test-rig controller's command line.
#include <iostream>

#include "commands.hpp"
#include "sistr/core/error.hpp"

int main(int argc, char** argv) {
    CLI::App app{"sistr: hardware-in-the-loop test rig for laser range finders in obscurants"};
    app.require_subcommand(1);
    const sistr::cli::Command commands[] = {
        sistr::cli::AddRunCommand(app),
        sistr::cli::AddCheckCommand(app),
        sistr::cli::AddRigEmulatorCommand(app),
        sistr::cli::AddReportCommand(app),
        sistr::cli::AddCampaignReportCommand(app),
        sistr::cli::AddCalibrateSmokeCommand(app),
        sistr::cli::AddRegressCommand(app),
        sistr::cli::AddBenchCommand(app),
        sistr::cli::AddLmsEmulatorCommand(app),
        sistr::cli::AddLmsLogCommand(app),
        sistr::cli::AddImportCarmenCommand(app),
        sistr::cli::AddImportCommand(app),
        sistr::cli::AddExportCommand(app),
        sistr::cli::AddRunsCommand(app),
        sistr::cli::AddMergeCommand(app),
        sistr::cli::AddDiagnoseCommand(app),
        sistr::cli::AddMapCommand(app),
        sistr::cli::AddMapEvalCommand(app),
        sistr::cli::AddLzCommand(app),
    };
    CLI11_PARSE(app, argc, argv);
    try {
        for (const auto& command : commands) {
            if (command.subcommand->parsed()) return command.body();
        }
    } catch (const sistr::Error& e) {
        std::cerr << "sistr: " << e.what() << '\n';
        return sistr::cli::kExitError;
    }
    return sistr::cli::kExitError;
}
