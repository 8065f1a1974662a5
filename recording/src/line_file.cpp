#include "line_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "sistr/core/error.hpp"

namespace sistr::recording {
namespace {

// Buffered lines are written once they reach this size even without a Flush: memory stays
// bounded, and the write still ends at a line end.
constexpr std::size_t kMaxPendingBytes = 1 << 16;

}  // namespace

LineFile::LineFile(const std::filesystem::path& file) : path_(file) {
    fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) throw Error(file.string() + ": cannot create: " + std::strerror(errno));
}

LineFile::~LineFile() {
    if (fd_ < 0) return;
    if (!WritePending()) {
        std::error_code ignored;  // destructors must not throw; Flush is where a caller learns
        std::filesystem::resize_file(path_, durable_, ignored);
    }
    ::close(fd_);
}

bool LineFile::WritePending() {
    std::size_t done = 0;
    while (done < pending_.size()) {
        const ssize_t n = ::write(fd_, pending_.data() + done, pending_.size() - done);
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        done += static_cast<std::size_t>(n);
    }
    durable_ += pending_.size();
    durable_writes_ = writes_;
    pending_.clear();
    return true;
}

void LineFile::Fail(int error) {
    failure_ = path_.string() + ": write failed: " + std::strerror(error) +
               " (the file keeps the " + std::to_string(durable_) + " bytes written before)";
    ::close(fd_);
    fd_ = -1;
    // A short write may have left part of a row: cut it off.
    std::error_code ignored;  // the message above is what the user needs
    std::filesystem::resize_file(path_, durable_, ignored);
    throw Error(failure_);
}

void LineFile::Write(std::string_view lines) {
    if (fd_ < 0) throw Error(failure_);
    pending_ += lines;
    ++writes_;
    if (pending_.size() >= kMaxPendingBytes && !WritePending()) Fail(errno);
}

void LineFile::Flush() {
    if (fd_ < 0) throw Error(failure_);
    if (!WritePending()) Fail(errno);
}

}  // namespace sistr::recording
