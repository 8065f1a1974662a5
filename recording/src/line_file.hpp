#pragma once
// An append-only text file of whole lines (gantry.csv, scans.csv). Lines are buffered here and
// reach the kernel only whole, in one write(2) per flush, so a process killed at any moment (a
// SIGKILL, a crash) leaves the file ending at a line end: stdio's buffer would hand it half a row
// whenever it filled. When the disk refuses a write (full, a file-size limit, an I/O error) the
// file is cut back to what the last successful flush wrote, so a reader never meets half a row,
// and every later write fails with the same message.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace sistr::recording {

class LineFile {
  public:
    explicit LineFile(const std::filesystem::path& file);  // truncates; throws sistr::Error
    ~LineFile();  // writes what is buffered; a failure there leaves the file at its last flush
    LineFile(const LineFile&) = delete;
    LineFile& operator=(const LineFile&) = delete;

    void Write(std::string_view lines);  // whole lines; throws sistr::Error when the disk refuses
    void Flush();                        // throws sistr::Error when the disk refuses
    // Calls of Write so far; after a failure, those the file kept.
    std::size_t Writes() const { return failure_.empty() ? writes_ : durable_writes_; }

  private:
    // Hands the buffered lines to the kernel; false (errno set) when it refuses them.
    bool WritePending();
    [[noreturn]] void Fail(int error);
    std::filesystem::path path_;
    int fd_ = -1;
    std::string pending_;         // whole lines not yet written
    std::uintmax_t durable_ = 0;  // bytes the kernel took at the last successful flush
    std::size_t writes_ = 0;
    std::size_t durable_writes_ = 0;
    std::string failure_;
};

}  // namespace sistr::recording
