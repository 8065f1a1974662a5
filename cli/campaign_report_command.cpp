// sistr campaign-report DIR [--out REPORT_DIR] [--beams FIRST-LAST]: the campaign's own page
// (reports/campaign_report.hpp) from the directory `sistr run CAMPAIGN --out DIR` wrote, which
// writes it itself at the end of a campaign; this command writes it again, for other beams.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "sistr/reports/campaign_report.hpp"

namespace sistr::cli {

// One line per swept value, as the page's table.
void PrintCampaignStatistics(const reports::CampaignStatistics& stats) {
    for (const reports::CampaignPoint& p : stats.points) {
        const auto cm = [](const std::optional<reports::AcrossRuns>& v) {
            char text[48];
            if (!v) return std::string("-");
            std::snprintf(text, sizeof(text), "%.2f +- %.2f cm", v->mean * 100.0, v->sd * 100.0);
            return std::string(text);
        };
        std::printf("%-48s %zu runs: mean %s, sd %s, no return %.1f +- %.1f %%\n", p.swept.c_str(),
                    p.runs.size(), cm(p.mean_range_m).c_str(), cm(p.range_sd_m).c_str(),
                    100.0 * p.no_return_fraction.mean, 100.0 * p.no_return_fraction.sd);
    }
    for (const std::string& note : stats.notes) std::printf("%s\n", note.c_str());
}

Command AddCampaignReportCommand(CLI::App& app) {
    auto* command = app.add_subcommand(
        "campaign-report",
        "A campaign's page: the swept value against the Fig. 6 statistics of the middle beams");
    struct Arguments {
        std::string dir;
        std::string out;
        std::string beams;
    };
    auto args = std::make_shared<Arguments>();
    command->add_option("DIR", args->dir, "The campaign's --out directory (holds campaign.json)")
        ->required()
        ->check(CLI::ExistingDirectory);
    command->add_option("--out", args->out, "Report directory to write (default: DIR/report)");
    command->add_option("--beams", args->beams,
                        "Beams to gather, FIRST-LAST (default: within 1 deg of the middle beam)");
    return {command, [args]() {
                const std::filesystem::path dir = args->dir;
                const std::filesystem::path out =
                    args->out.empty() ? dir / "report" : std::filesystem::path(args->out);
                reports::BeamSpan beams;
                if (!args->beams.empty()) beams = reports::ParseBeamSpan(args->beams);
                PrintCampaignStatistics(reports::WriteCampaignReport(dir, out, beams));
                std::cout << "campaign report: "
                          << (out / reports::CampaignReportFiles{}.html).string() << '\n';
                return kExitOk;
            }};
}

}  // namespace sistr::cli
