#include "gz_line_reader.hpp"

#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <system_error>

#include "sistr/core/error.hpp"

namespace sistr::recording {

GzLineReader::GzLineReader(const std::filesystem::path& file) : name_(file.string()) {
    gzFile gz = gzopen(file.c_str(), "rb");
    if (gz == nullptr) throw Error(name_ + ": cannot open: " + std::strerror(errno));
    // 128 KiB reads for the large logs, but no more than the file holds (zlib's 8 KiB at least):
    // zlib allocates three times the buffer, which a small file would never fill.
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(file, error);
    const std::uintmax_t buffer =
        error ? std::uintmax_t{1} << 17 : std::clamp<std::uintmax_t>(size, 8192, 1 << 17);
    gzbuffer(gz, static_cast<unsigned>(buffer));
    file_ = gz;
}

GzLineReader::~GzLineReader() {
    if (file_ != nullptr) gzclose(static_cast<gzFile>(file_));
}

bool GzLineReader::Next(std::string& line) {
    gzFile gz = static_cast<gzFile>(file_);
    line.clear();
    char buffer[8192];
    // A line longer than the buffer arrives in pieces; a piece ends the line when it holds '\n'.
    while (gzgets(gz, buffer, sizeof(buffer)) != nullptr) {
        const std::size_t length = std::strlen(buffer);
        line.append(buffer, length);
        if (length > 0 && buffer[length - 1] == '\n') break;
    }
    int status = Z_OK;
    const char* message = gzerror(gz, &status);
    if (status != Z_OK && status != Z_STREAM_END) throw Error(name_ + ": " + message);
    if (line.empty() && gzeof(gz)) return false;
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    return true;
}

}  // namespace sistr::recording
