#pragma once
// The one way a CSV file is written (results, reports and the recording's side files alike):
// every number in FormatNumber's shortest form that reads back to the same double, every write
// checked, a failure an Error naming the file. gantry.csv and scans.csv have their own writers
// (gantry_csv.hpp, scans_csv.hpp) for their ordering checks, on the same LineFile and numbers.
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace sistr::recording {

class LineFile;

// One row, field by field; the writer ends the line.
class CsvRow {
  public:
    CsvRow& Number(double value);      // FormatNumber: exact round trip
    CsvRow& Integer(long long value);  // counts, indices and 0/1 flags
    // Quoted (RFC 4180: doubled quotes inside) when it holds a comma, a quote or a line break.
    CsvRow& Text(std::string_view text);
    const std::string& Line() const { return line_; }

  private:
    void Separate();
    std::string line_;
    bool empty_ = true;
};

class CsvWriter {
  public:
    // Creates (truncates) `file` and writes `header` (the column names, comma separated, without
    // the line end); throws sistr::Error naming the file when it cannot.
    CsvWriter(const std::filesystem::path& file, std::string_view header);
    ~CsvWriter();
    CsvWriter(const CsvWriter&) = delete;
    CsvWriter& operator=(const CsvWriter&) = delete;

    void Write(const CsvRow& row);  // throws sistr::Error "FILE: write failed: ..."
    // Flushes what is buffered; throws as Write. Call before the file is read or reported.
    void Close();

  private:
    std::unique_ptr<LineFile> file_;
};

}  // namespace sistr::recording
