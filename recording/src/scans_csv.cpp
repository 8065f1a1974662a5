#include "sistr/recording/scans_csv.hpp"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <string>

#include "line_file.hpp"
#include "sistr/core/error.hpp"
#include "sistr/recording/csv_fields.hpp"

namespace sistr::recording {
namespace {

std::string Header(int beams) {
    std::string header = "t";
    for (int b = 0; b < beams; ++b) header += ",r" + std::to_string(b);
    return header;
}

template <typename T>
std::string Row(double t, std::span<const T> ranges) {
    std::string row = FormatNumber(t);
    char buffer[16];
    for (T r : ranges) {
        row += ',';
        const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), r);
        row.append(buffer, end);
    }
    row += '\n';
    return row;
}

}  // namespace

ScansCsvWriter::ScansCsvWriter(const std::filesystem::path& file, int beams)
    : path_(file), file_(std::make_unique<LineFile>(file)), beams_(beams) {
    file_->Write(Header(beams) + "\n");
    file_->Flush();  // a run killed before its first scan still leaves a valid, empty scans.csv
}

ScansCsvWriter::~ScansCsvWriter() = default;

void ScansCsvWriter::WriteRow(double t, const std::string& row) {
    if (rows_ > 0 && !(t > last_t_)) {
        throw Error(path_.string() + ": scan time " + FormatNumber(t) +
                    " does not increase after " + FormatNumber(last_t_));
    }
    file_->Write(row);
    last_t_ = t;
    ++rows_;
}

void ScansCsvWriter::Append(double t, std::span<const std::int32_t> ranges) {
    if (static_cast<int>(ranges.size()) != beams_) {
        throw Error(path_.string() + ": a scan of " + std::to_string(ranges.size()) +
                    " ranges, expected " + std::to_string(beams_));
    }
    WriteRow(t, Row(t, ranges));
}

void ScansCsvWriter::Append(double t, std::span<const std::uint16_t> ranges) {
    if (static_cast<int>(ranges.size()) != beams_) {
        throw Error(path_.string() + ": a scan of " + std::to_string(ranges.size()) +
                    " ranges, expected " + std::to_string(beams_));
    }
    WriteRow(t, Row(t, ranges));
}

void ScansCsvWriter::Flush() { file_->Flush(); }

std::size_t ScansCsvWriter::Rows() const { return file_->Writes() - 1; }  // less the header

ScanTable ReadScansCsv(const std::filesystem::path& file, int beams) {
    std::ifstream in;
    const std::string name = file.string();
    std::string line = OpenCsvWithHeader(file, in);
    if (line != Header(beams)) {
        const auto columns = SplitCsvLine(line).size();
        throw Error(name + " line 1: header has " + std::to_string(columns) +
                    " columns, expected t,r0,...,r" + std::to_string(beams - 1) + " (" +
                    std::to_string(beams + 1) + " columns for the sensor's " +
                    std::to_string(beams) + " beams)");
    }
    ScanTable table;
    table.beams = beams;
    std::size_t line_number = 1;
    while (std::getline(in, line)) {
        ++line_number;
        if (line.empty() || line == "\r") continue;
        const auto fields = SplitCsvLine(line);
        if (static_cast<int>(fields.size()) != beams + 1) {
            throw Error(name + " line " + std::to_string(line_number) + ": " +
                        std::to_string(fields.size()) + " fields, expected " +
                        std::to_string(beams + 1));
        }
        const double t = ParseFiniteNumber(fields[0], name, line_number, "t");
        if (!table.t.empty() && !(t > table.t.back())) {
            throw Error(name + " line " + std::to_string(line_number) + ", column t: time " +
                        std::string(fields[0]) + " does not increase");
        }
        table.t.push_back(t);
        for (int b = 0; b < beams; ++b) {
            const std::string_view f = fields[static_cast<std::size_t>(b) + 1];
            std::int32_t value = -1;
            const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), value);
            if (ec != std::errc() || end != f.data() + f.size() || value < 0) {
                throw Error(name + " line " + std::to_string(line_number) + ", column r" +
                            std::to_string(b) + ": '" + std::string(f) +
                            "' is not a non-negative integer range");
            }
            table.ranges.push_back(value);
        }
    }
    return table;
}

}  // namespace sistr::recording
