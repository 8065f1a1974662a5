#pragma once
// scans.csv (spec section 3): a header `t,r0,...,r{N-1}`, then one row per scan: the time in
// seconds (strictly increasing) and N integer ranges in the sensor's units, 0 = no return.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <span>
#include <vector>

namespace sistr::recording {

class LineFile;  // whole lines, cut back to the last flush when the disk refuses

// All scans of a recording, row-major: range of scan s, beam b at ranges[s * beams + b].
struct ScanTable {
    int beams = 0;
    std::vector<double> t;
    std::vector<std::int32_t> ranges;

    std::size_t Scans() const { return t.size(); }
    std::span<const std::int32_t> Row(std::size_t scan) const {
        return {ranges.data() + scan * static_cast<std::size_t>(beams),
                static_cast<std::size_t>(beams)};
    }
};

class ScansCsvWriter {
  public:
    ScansCsvWriter(const std::filesystem::path& file, int beams);  // truncates; writes the header
    ~ScansCsvWriter();
    ScansCsvWriter(const ScansCsvWriter&) = delete;
    ScansCsvWriter& operator=(const ScansCsvWriter&) = delete;

    // Throws sistr::Error when t does not increase, the row has the wrong length, or the disk
    // refuses.
    void Append(double t, std::span<const std::int32_t> ranges);
    void Append(double t, std::span<const std::uint16_t> ranges);
    void Flush();
    // Rows written; after a write failed, the rows the file kept (it is cut back to whole rows).
    std::size_t Rows() const;

  private:
    void WriteRow(double t, const std::string& row);
    std::filesystem::path path_;
    std::unique_ptr<LineFile> file_;
    int beams_ = 0;
    std::size_t rows_ = 0;
    double last_t_ = 0.0;
};

// Reads and validates scans.csv against the expected beam count: the exact header, N + 1 fields
// per row, a finite time, non-negative integer ranges, strictly increasing times. Errors name
// file, line and column.
ScanTable ReadScansCsv(const std::filesystem::path& file, int beams);

}  // namespace sistr::recording
