#include "sistr/recording/csv_writer.hpp"

#include "line_file.hpp"
#include "sistr/recording/csv_fields.hpp"

namespace sistr::recording {

void CsvRow::Separate() {
    if (!empty_) line_ += ',';
    empty_ = false;
}

CsvRow& CsvRow::Number(double value) {
    Separate();
    line_ += FormatNumber(value);
    return *this;
}

CsvRow& CsvRow::Integer(long long value) {
    Separate();
    line_ += std::to_string(value);
    return *this;
}

CsvRow& CsvRow::Text(std::string_view text) {
    Separate();
    if (text.find_first_of(",\"\n") == std::string_view::npos) {
        line_ += text;
        return *this;
    }
    line_ += '"';
    for (char c : text) {
        if (c == '"') line_ += '"';
        line_ += c;
    }
    line_ += '"';
    return *this;
}

CsvWriter::CsvWriter(const std::filesystem::path& file, std::string_view header)
    : file_(std::make_unique<LineFile>(file)) {
    file_->Write(std::string(header) + '\n');
}

CsvWriter::~CsvWriter() = default;

void CsvWriter::Write(const CsvRow& row) { file_->Write(row.Line() + '\n'); }

void CsvWriter::Close() { file_->Flush(); }

}  // namespace sistr::recording
