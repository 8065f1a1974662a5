#include "sistr/core/liveness_lock.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "sistr/core/error.hpp"

namespace sistr {
namespace {

struct flock OneByte(short type, std::int64_t byte) {
    struct flock lock {};
    lock.l_type = type;
    lock.l_whence = SEEK_SET;
    lock.l_start = static_cast<off_t>(byte);
    lock.l_len = 1;
    lock.l_pid = 0;  // required by F_OFD_*
    return lock;
}

}  // namespace

LivenessLock::LivenessLock(const std::filesystem::path& file, std::int64_t byte) {
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd_ < 0) {
        throw Error(file.string() + ": cannot open the lock file: " + std::strerror(errno));
    }
    struct flock lock = OneByte(F_WRLCK, byte);
    if (::fcntl(fd_, F_OFD_SETLK, &lock) != 0) {
        const int error = errno;
        ::close(fd_);
        throw Error(file.string() + ": cannot lock byte " + std::to_string(byte) +
                    (error == EAGAIN || error == EACCES
                         ? ": another process holds it"
                         : std::string(": ") + std::strerror(error)));
    }
}

LivenessLock::~LivenessLock() { ::close(fd_); }

LivenessProbe::LivenessProbe(const std::filesystem::path& file) : file_(file) {
    fd_ = ::open(file_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0 && errno != ENOENT) {
        throw Error(file_.string() + ": cannot read the lock file: " + std::strerror(errno));
    }
}

LivenessProbe::~LivenessProbe() {
    if (fd_ >= 0) ::close(fd_);
}

bool LivenessProbe::Held(std::int64_t byte) const {
    if (fd_ < 0) return false;
    struct flock lock = OneByte(F_WRLCK, byte);
    if (::fcntl(fd_, F_OFD_GETLK, &lock) != 0) {
        throw Error(file_.string() + ": cannot test the lock on byte " + std::to_string(byte) +
                    ": " + std::strerror(errno));
    }
    return lock.l_type != F_UNLCK;
}

}  // namespace sistr
