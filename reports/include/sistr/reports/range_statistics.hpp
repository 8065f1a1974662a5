#pragma once
// The statistics of the seed paper's Fig. 6: the ranges a set of beams reported over a run
// (by default the beams within 1 deg of the middle beam, where the characterisation target
// sits), with the count of no-returns kept apart from the numbers.
#include <filesystem>
#include <string>
#include <vector>

#include "sistr/recording/recording_metadata.hpp"
#include "sistr/recording/scans_csv.hpp"

namespace sistr::reports {

struct BeamSpan {
    int first = -1;  // -1: the beams within 1 deg of the middle beam
    int last = -1;
};

// "178-182" or "180"; throws sistr::Error naming the text.
BeamSpan ParseBeamSpan(const std::string& text);

struct RangeStatistics {
    std::string name;  // the recording's name
    std::filesystem::path recording;
    int beam_first = 0;
    int beam_last = 0;
    std::size_t samples = 0;       // beam readings in the span, returns and no-returns
    std::size_t no_returns = 0;    // readings of 0
    double mean_m = 0.0;           // over the returns
    double sd_m = 0.0;             // sample standard deviation over the returns
    std::vector<double> ranges_m;  // every return, in recording order

    double NoReturnFraction() const {
        return samples == 0 ? 0.0 : static_cast<double>(no_returns) / static_cast<double>(samples);
    }
};

// Reads DIR/recording.json and DIR/scans.csv (errors name file, line and column).
RangeStatistics ComputeRangeStatistics(const std::filesystem::path& recording_dir, BeamSpan span);
// The same over a recording already read (`recording_dir` names it in messages).
RangeStatistics ComputeRangeStatistics(const recording::RecordingMetadata& meta,
                                       const recording::ScanTable& scans,
                                       const std::filesystem::path& recording_dir, BeamSpan span);

}  // namespace sistr::reports

namespace sistr::reports {
// OUT.json: one object per run (name, recording, beams, samples, returns, no_returns,
// no_return_fraction, mean_m, sd_m), in the order given.
void WriteRangeStatisticsJson(const std::vector<RangeStatistics>& runs,
                              const std::filesystem::path& json_file);
// OUT.csv: the same numbers, a header line then one row per run (name quoted when it holds a
// comma or a quote): name,beam_first,beam_last,samples,returns,no_returns,no_return_fraction,
// mean_m,sd_m.
void WriteRangeStatisticsCsv(const std::vector<RangeStatistics>& runs,
                             const std::filesystem::path& csv_file);
}  // namespace sistr::reports
