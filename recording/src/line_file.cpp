#include "line_file.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>

#include "sistr/core/error.hpp"

namespace sistr::recording {

LineFile::LineFile(const std::filesystem::path& file) : path_(file) {
    file_ = std::fopen(file.c_str(), "w");
    if (file_ == nullptr) throw Error(file.string() + ": cannot create: " + std::strerror(errno));
}

LineFile::~LineFile() {
    if (file_ != nullptr) std::fclose(file_);
}

void LineFile::Fail(int error) {
    failure_ = path_.string() + ": write failed: " + std::strerror(error) +
               " (the file keeps the " + std::to_string(durable_) + " bytes written before)";
    // fclose flushes what is still buffered, which may append part of a row; cut it off after.
    std::fclose(file_);
    file_ = nullptr;
    std::error_code ignored;  // the message above is what the user needs
    std::filesystem::resize_file(path_, durable_, ignored);
    throw Error(failure_);
}

void LineFile::Write(std::string_view lines) {
    if (file_ == nullptr) throw Error(failure_);
    if (std::fwrite(lines.data(), 1, lines.size(), file_) != lines.size()) Fail(errno);
    written_ += lines.size();
    ++writes_;
}

void LineFile::Flush() {
    if (file_ == nullptr) throw Error(failure_);
    if (std::fflush(file_) != 0) Fail(errno);
    durable_ = written_;
    durable_writes_ = writes_;
}

}  // namespace sistr::recording
