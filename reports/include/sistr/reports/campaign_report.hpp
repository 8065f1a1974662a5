#pragma once
// A campaign's answer (docs/campaigns.md): for each value of the swept key(s), the seed paper's
// Fig. 6 statistics of the beams about the middle beam (mean range, range sd, no-return share),
// each averaged over the runs with that value (its seeds and repeats) with their spread across
// those runs, as one figure against the swept value and one table. For smoke_sweep.yaml: where
// the LMS200 stops seeing the sheet 3 m ahead, and what it reports instead.
//
// Input: a campaign directory as `sistr run CAMPAIGN --out DIR` writes it, DIR/campaign.json
// (each run's name, `swept` values, `seed`, `recording` and `exit_status`) and DIR/<run>/.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sistr/reports/range_statistics.hpp"

namespace sistr::reports {

// A quantity over the runs of one swept value: its mean and the sample standard deviation
// across runs (0 for a single run). Absent where no run has a number (no returns at all).
struct AcrossRuns {
    std::size_t runs = 0;
    double mean = 0.0;
    double sd = 0.0;
};

struct CampaignPoint {
    std::string swept;                       // "obscurant={type: uniform, visibility_m: 15}"
    std::string label;                       // short, for the figure's axis: "uniform 15"
    std::optional<double> numeric_value;     // the value, when one key is swept over numbers
    std::vector<std::string> runs;           // the runs averaged (completed, with scans)
    std::optional<AcrossRuns> mean_range_m;  // over the runs with returns
    std::optional<AcrossRuns> range_sd_m;    // over the runs with two returns or more
    AcrossRuns no_return_fraction;           // every run counts
};

struct CampaignStatistics {
    std::string campaign;
    std::string swept_keys;  // "obscurant", or "a, b" when several are swept
    int beam_first = 0;
    int beam_last = 0;
    std::vector<CampaignPoint> points;  // in the campaign's order of values
    std::vector<std::string> notes;     // runs left out and why
};

// Reads DIR/campaign.json and every completed run's scans.csv. Throws sistr::Error naming the
// file and key when campaign.json is unreadable or lacks what the report needs, or when no run
// has scans.
CampaignStatistics ComputeCampaignStatistics(const std::filesystem::path& campaign_dir,
                                             BeamSpan beams = {});

struct CampaignReportFiles {
    std::string html = "campaign.html";
    std::string figure_png = "campaign_statistics.png";
    std::string csv = "campaign_statistics.csv";
    std::string json = "campaign_statistics.json";
};

// Writes OUT/campaign.html (figure embedded), the figure and the numbers as CSV and JSON.
CampaignStatistics WriteCampaignReport(const std::filesystem::path& campaign_dir,
                                       const std::filesystem::path& out_dir, BeamSpan beams = {});

}  // namespace sistr::reports
