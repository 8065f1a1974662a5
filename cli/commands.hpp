#pragma once
// The sistr subcommands. Each adds itself to the app and runs when chosen; the exit status
// it returns is one of ExitCode.
#include <CLI/CLI.hpp>
#include <functional>

namespace sistr::reports {
struct CampaignStatistics;
}

namespace sistr::cli {

enum ExitCode : int {
    kExitOk = 0,
    kExitError = 1,  // bad input, a trajectory that cannot be flown, a file that cannot be written
    kExitIncomplete =
        3,  // the run started but did not finish: rig unreachable, link lost, fault, e-stop
    kExitInterrupted = 4,  // stopped by SIGINT; the data so far is kept
};

// A subcommand and its body, run after parsing when the subcommand was chosen.
struct Command {
    CLI::App* subcommand = nullptr;
    std::function<int()> body;
};

Command AddRunCommand(CLI::App& app);
Command AddCheckCommand(CLI::App& app);
Command AddRigEmulatorCommand(CLI::App& app);
Command AddBenchCommand(CLI::App& app);
Command AddReportCommand(CLI::App& app);
Command AddCampaignReportCommand(CLI::App& app);
// One line per swept value of a campaign report (campaign_report_command.cpp; `sistr run
// CAMPAIGN` prints it too).
void PrintCampaignStatistics(const reports::CampaignStatistics& stats);
Command AddCalibrateSmokeCommand(CLI::App& app);
Command AddRegressCommand(CLI::App& app);
Command AddLmsEmulatorCommand(CLI::App& app);
Command AddLmsLogCommand(CLI::App& app);
Command AddImportCarmenCommand(CLI::App& app);
Command AddImportCommand(CLI::App& app);
Command AddExportCommand(CLI::App& app);
Command AddRunsCommand(CLI::App& app);
Command AddMergeCommand(CLI::App& app);
Command AddDiagnoseCommand(CLI::App& app);
Command AddMapCommand(CLI::App& app);
Command AddMapEvalCommand(CLI::App& app);
Command AddLzCommand(CLI::App& app);

}  // namespace sistr::cli
