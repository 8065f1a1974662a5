#include "sistr/recording/gantry_csv.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "line_file.hpp"
#include "sistr/core/error.hpp"
#include "sistr/recording/csv_fields.hpp"

namespace sistr::recording {
namespace {
constexpr std::size_t kGantryColumns = 13;
}  // namespace

GantryCsvWriter::GantryCsvWriter(const std::filesystem::path& file)
    : path_(file), file_(std::make_unique<LineFile>(file)) {
    file_->Write(std::string(kGantryHeader) + "\n");
    file_->Flush();
}

GantryCsvWriter::~GantryCsvWriter() = default;

void GantryCsvWriter::Append(const GantrySample& sample) {
    if (rows_ > 0 && !(sample.t > last_t_)) {
        throw Error(path_.string() + ": sample time " + FormatNumber(sample.t) +
                    " does not increase after " + FormatNumber(last_t_));
    }
    std::string row = FormatNumber(sample.t);
    for (const Pose* pose : {&sample.commanded, &sample.encoder}) {
        for (double v : pose->values) {
            row += ',';
            row += FormatNumber(v);
        }
    }
    row += '\n';
    file_->Write(row);
    last_t_ = sample.t;
    ++rows_;
}

void GantryCsvWriter::Flush() { file_->Flush(); }

std::size_t GantryCsvWriter::Rows() const { return file_->Writes() - 1; }  // less the header

std::vector<GantrySample> ReadGantryCsv(const std::filesystem::path& file) {
    std::ifstream in;
    const std::string name = file.string();
    std::string line = OpenCsvWithHeader(file, in);
    if (line != kGantryHeader) {
        throw Error(name + " line 1: header is '" + line.substr(0, 60) + "', expected '" +
                    std::string(kGantryHeader) + "'");
    }
    const auto columns = SplitCsvLine(kGantryHeader);
    std::vector<GantrySample> samples;
    std::size_t line_number = 1;
    while (std::getline(in, line)) {
        ++line_number;
        if (line.empty() || line == "\r") continue;
        const auto fields = SplitCsvLine(line);
        if (fields.size() != kGantryColumns) {
            throw Error(name + " line " + std::to_string(line_number) + ": " +
                        std::to_string(fields.size()) + " fields, expected " +
                        std::to_string(kGantryColumns));
        }
        std::array<double, kGantryColumns> v{};
        for (std::size_t c = 0; c < kGantryColumns; ++c) {
            v[c] = ParseFiniteNumber(fields[c], name, line_number, columns[c]);
        }
        if (!samples.empty() && !(v[0] > samples.back().t)) {
            throw Error(name + " line " + std::to_string(line_number) + ", column t: time " +
                        std::string(fields[0]) + " does not increase");
        }
        GantrySample sample;
        sample.t = v[0];
        for (int i = 0; i < kAxisCount; ++i) {
            sample.commanded.values[i] = v[1 + i];
            sample.encoder.values[i] = v[7 + i];
        }
        samples.push_back(sample);
    }
    if (samples.size() < 2) throw Error(name + ": fewer than 2 samples");
    return samples;
}

}  // namespace sistr::recording
