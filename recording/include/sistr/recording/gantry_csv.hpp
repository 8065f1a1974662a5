#pragma once
// gantry.csv (spec section 3): a header line, then one row per rig sample with strictly
// increasing times: t, the commanded pose cmd_*, the encoder pose enc_*.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "sistr/core/gantry_sample.hpp"

namespace sistr::recording {

class LineFile;  // whole lines, cut back to the last flush when the disk refuses

inline constexpr std::string_view kGantryHeader =
    "t,cmd_x,cmd_y,cmd_z,cmd_roll,cmd_pitch,cmd_yaw,enc_x,enc_y,enc_z,enc_roll,enc_pitch,enc_yaw";

// Appends rows as the rig delivers them; Flush() pushes them to the file system so a run that
// dies keeps every row flushed before it.
class GantryCsvWriter {
  public:
    explicit GantryCsvWriter(const std::filesystem::path& file);  // truncates; writes the header
    ~GantryCsvWriter();
    GantryCsvWriter(const GantryCsvWriter&) = delete;
    GantryCsvWriter& operator=(const GantryCsvWriter&) = delete;

    void Append(const GantrySample& sample);  // throws sistr::Error if t does not increase
    void Flush();                             // throws sistr::Error when the disk refuses
    // Rows written; after a write failed, the rows the file kept (it is cut back to whole rows).
    std::size_t Rows() const;

  private:
    std::filesystem::path path_;
    std::unique_ptr<LineFile> file_;
    std::size_t rows_ = 0;
    double last_t_ = 0.0;
};

// Reads and validates gantry.csv: the exact header, 13 finite numbers per row, strictly
// increasing times, at least two samples. Errors name file, line and column.
std::vector<GantrySample> ReadGantryCsv(const std::filesystem::path& file);

}  // namespace sistr::recording
