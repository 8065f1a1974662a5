#include "sistr/reports/campaign_report.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "campaign_figure.hpp"
#include "sistr/core/error.hpp"
#include "sistr/core/number_format.hpp"
#include "sistr/recording/csv_writer.hpp"
#include "sistr/recording/json_fields.hpp"
#include "sistr/reports/section_page.hpp"

namespace sistr::reports {
namespace {

std::string Cm(const std::optional<AcrossRuns>& v, bool spread) {
    if (!v) return "-";
    return Fixed((spread ? v->sd : v->mean) * 100.0, 2);
}

std::string Percent(const AcrossRuns& v, bool spread) {
    return Fixed((spread ? v.sd : v.mean) * 100.0, 1);
}

PageTable PointsTable(const CampaignStatistics& stats) {
    PageTable table;
    table.header = {stats.swept_keys, "runs",           "mean range (cm)", "+- across runs",
                    "range sd (cm)",  "+- across runs", "no returns (%)",  "+- across runs"};
    for (const CampaignPoint& p : stats.points) {
        table.rows.push_back({p.swept, std::to_string(p.runs.size()), Cm(p.mean_range_m, false),
                              Cm(p.mean_range_m, true), Cm(p.range_sd_m, false),
                              Cm(p.range_sd_m, true), Percent(p.no_return_fraction, false),
                              Percent(p.no_return_fraction, true)});
    }
    return table;
}

// The answer in words: the first value whose mean range leaves the first value's (the reference,
// clear air in smoke_sweep.yaml) by more than three of the reference's range sds, and what the
// sensor reports there.
std::string Answer(const CampaignStatistics& stats) {
    const CampaignPoint& reference = stats.points.front();
    if (!reference.mean_range_m || !reference.range_sd_m) {
        return "The first value (" + reference.label +
               ") has too few returns to serve as the reference.";
    }
    const double ref_mean = reference.mean_range_m->mean;
    const double tolerance = 3.0 * reference.range_sd_m->mean;
    for (const CampaignPoint& p : stats.points) {
        const bool lost = !p.mean_range_m || std::abs(p.mean_range_m->mean - ref_mean) > tolerance;
        if (!lost) continue;
        return "From " + p.swept + " on the middle beams no longer read the first value's " +
               Fixed(ref_mean * 100.0, 2) + " cm (within 3 x its range sd, " +
               Fixed(tolerance * 100.0, 2) + " cm): they read " +
               (p.mean_range_m ? Fixed(p.mean_range_m->mean * 100.0, 2) + " cm" : "nothing") +
               ", with " + Percent(p.no_return_fraction, false) + " % no returns.";
    }
    return "Every value reads the first value's " + Fixed(ref_mean * 100.0, 2) +
           " cm within 3 x its range sd (" + Fixed(tolerance * 100.0, 2) + " cm).";
}

nlohmann::json AcrossJson(const std::optional<AcrossRuns>& v) {
    if (!v) return nullptr;
    return {{"runs", v->runs}, {"mean", v->mean}, {"sd", v->sd}};
}

void WriteNumbers(const CampaignStatistics& stats, const std::filesystem::path& out,
                  const CampaignReportFiles& files) {
    recording::CsvWriter csv(out / files.csv,
                             "swept,runs,mean_range_m,mean_range_sd_across_runs_m,range_sd_m,"
                             "range_sd_sd_across_runs_m,no_return_fraction,"
                             "no_return_fraction_sd_across_runs");
    nlohmann::json json{{"campaign", stats.campaign},
                        {"swept_keys", stats.swept_keys},
                        {"beams", {stats.beam_first, stats.beam_last}},
                        {"points", nlohmann::json::array()}};
    for (const CampaignPoint& p : stats.points) {
        recording::CsvRow row;
        row.Text(p.swept).Integer(static_cast<long long>(p.runs.size()));
        for (const auto& v : {p.mean_range_m, p.range_sd_m}) {
            if (v) {
                row.Number(v->mean).Number(v->sd);
            } else {
                row.Text("").Text("");
            }
        }
        row.Number(p.no_return_fraction.mean).Number(p.no_return_fraction.sd);
        csv.Write(row);
        json["points"].push_back({{"swept", p.swept},
                                  {"label", p.label},
                                  {"runs", p.runs},
                                  {"mean_range_m", AcrossJson(p.mean_range_m)},
                                  {"range_sd_m", AcrossJson(p.range_sd_m)},
                                  {"no_return_fraction", AcrossJson(p.no_return_fraction)}});
    }
    csv.Close();
    recording::WriteJsonFile(out / files.json, json);
}

}  // namespace

CampaignStatistics WriteCampaignReport(const std::filesystem::path& campaign_dir,
                                       const std::filesystem::path& out, BeamSpan beams) {
    const CampaignStatistics stats = ComputeCampaignStatistics(campaign_dir, beams);
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    if (ec) throw Error(out.string() + ": cannot create: " + ec.message());
    const CampaignReportFiles files;
    WriteCampaignFigure(stats, out / files.figure_png);
    WriteNumbers(stats, out, files);

    PageSection answer;
    answer.heading = "The answer";
    answer.facts = {
        {"campaign", stats.campaign},
        {"swept", stats.swept_keys},
        {"beams", std::to_string(stats.beam_first) + "-" + std::to_string(stats.beam_last) +
                      " (seed paper Fig. 6's statistics of each run)"},
        {"values", std::to_string(stats.points.size())}};
    answer.notes.push_back(Answer(stats));
    answer.tables.push_back(PointsTable(stats));
    answer.notes.push_back(
        "Each value's figures are the mean over its runs (seeds, repeats); the +- columns and "
        "the error bars are the sample standard deviation across those runs (0 for one run). "
        "Mean range and sd are over the returns only; a value none of whose runs had a return "
        "shows '-'.");
    for (const std::string& note : stats.notes) answer.notes.push_back(note);
    answer.figures.push_back(
        {files.figure_png, "Mean range, range sd and no-return share against " + stats.swept_keys +
                               " (error bars: the spread across runs)"});
    PageSection numbers;
    numbers.heading = "Files";
    numbers.facts = {{"figure", files.figure_png}, {"CSV", files.csv}, {"JSON", files.json}};
    WriteSectionPage(out / files.html, "sistr campaign " + stats.campaign, {answer, numbers},
                     "campaign report");
    return stats;
}

}  // namespace sistr::reports
