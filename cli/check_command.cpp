// sistr check FILE: validate an experiment (or every run of a campaign) and report every place
// the rig could not fly it, without moving anything.
#include <algorithm>
#include <iostream>

#include "commands.hpp"
#include "sistr/core/trajectory.hpp"
#include "sistr/experiments/campaign.hpp"
#include "sistr/experiments/experiment.hpp"
#include "sistr/experiments/planned_run.hpp"

namespace sistr::cli {
namespace {

int CheckExperiment(const experiments::Experiment& experiment, const std::string& file) {
    const experiments::PlannedRun plan = experiments::PlanRun(experiment);
    std::size_t unflyable = 0;
    for (const rig::LimitViolation& v : plan.violations) {
        std::cout << (v.clipped ? "clipped: " : "cannot fly: ") << v.Describe() << '\n';
        if (!v.clipped) ++unflyable;
    }
    std::cout << file << ": " << ExperimentKindName(experiment.kind) << " '" << experiment.name
              << "', " << plan.setpoints.size() << " setpoints over " << Duration(plan.setpoints)
              << " s; ";
    if (unflyable > 0) {
        std::cout << unflyable << " place(s) cannot be flown (set `clip: true` to clip)\n";
        return kExitError;
    }
    std::cout << "ok to fly" << '\n';
    return kExitOk;
}

}  // namespace

Command AddCheckCommand(CLI::App& app) {
    auto* command =
        app.add_subcommand("check", "Validate an experiment or campaign file; nothing moves");
    auto file = std::make_shared<std::string>();
    command->add_option("FILE", *file, "Experiment or campaign YAML file")
        ->required()
        ->check(CLI::ExistingFile);
    return {command, [file]() {
                if (!experiments::IsCampaignFile(*file))
                    return CheckExperiment(experiments::LoadExperiment(*file), *file);
                const experiments::Campaign campaign = experiments::LoadCampaign(*file);
                int worst = kExitOk;
                for (const experiments::CampaignRun& run : campaign.runs) {
                    std::cout << run.name << " (" << run.conditions << "): ";
                    worst = std::max(worst, CheckExperiment(run.experiment, *file));
                }
                std::cout << *file << ": campaign '" << campaign.name << "', "
                          << campaign.runs.size() << " runs\n";
                return worst;
            }};
}

}  // namespace sistr::cli
