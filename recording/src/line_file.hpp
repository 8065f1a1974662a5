#pragma once
// An append-only text file of whole lines (gantry.csv, scans.csv). Writes are buffered; when the
// disk refuses one (full, a file-size limit, an I/O error) the file is cut back to what the last
// successful Flush made durable, so a reader never meets half a row, and every later write fails
// with the same message.
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>

namespace sistr::recording {

class LineFile {
  public:
    explicit LineFile(const std::filesystem::path& file);  // truncates; throws sistr::Error
    ~LineFile();
    LineFile(const LineFile&) = delete;
    LineFile& operator=(const LineFile&) = delete;

    void Write(std::string_view lines);  // whole lines; throws sistr::Error when the disk refuses
    void Flush();                        // throws sistr::Error when the disk refuses
    // Calls of Write so far; after a failure, those the file kept.
    std::size_t Writes() const { return failure_.empty() ? writes_ : durable_writes_; }

  private:
    [[noreturn]] void Fail(int error);
    std::filesystem::path path_;
    std::FILE* file_ = nullptr;
    std::uintmax_t written_ = 0;  // bytes handed to stdio
    std::uintmax_t durable_ = 0;  // bytes known written at the last successful flush
    std::size_t writes_ = 0;
    std::size_t durable_writes_ = 0;
    std::string failure_;
};

}  // namespace sistr::recording
