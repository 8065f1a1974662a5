#include "writer_lock.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include "sistr/core/error.hpp"

namespace sistr::store {
namespace {

struct flock RunByte(short type, std::int64_t run) {
    struct flock lock {};
    lock.l_type = type;
    lock.l_whence = SEEK_SET;
    lock.l_start = static_cast<off_t>(run);
    lock.l_len = 1;
    lock.l_pid = 0;  // required by F_OFD_*
    return lock;
}

}  // namespace

std::filesystem::path WriterLockFile(const std::filesystem::path& store_file) {
    return std::filesystem::path(store_file.string() + "-writers");
}

WriterLock::WriterLock(const std::filesystem::path& store_file, std::int64_t run) {
    const std::filesystem::path file = WriterLockFile(store_file);
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd_ < 0) {
        throw Error(file.string() +
                    ": cannot open the store's writer lock file: " + std::strerror(errno));
    }
    struct flock lock = RunByte(F_WRLCK, run);
    if (::fcntl(fd_, F_OFD_SETLK, &lock) != 0) {
        const int error = errno;
        ::close(fd_);
        throw Error(file.string() + ": cannot lock run " + std::to_string(run) +
                    (error == EAGAIN || error == EACCES
                         ? ": another writer holds it"
                         : std::string(": ") + std::strerror(error)));
    }
}

WriterLock::~WriterLock() { ::close(fd_); }

WriterLockProbe::WriterLockProbe(const std::filesystem::path& store_file)
    : file_(WriterLockFile(store_file)) {
    fd_ = ::open(file_.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd_ < 0 && errno != ENOENT) {
        throw Error(file_.string() +
                    ": cannot read the store's writer lock file: " + std::strerror(errno));
    }
}

WriterLockProbe::~WriterLockProbe() {
    if (fd_ >= 0) ::close(fd_);
}

bool WriterLockProbe::WriterAlive(std::int64_t run) const {
    if (fd_ < 0) return false;
    struct flock lock = RunByte(F_WRLCK, run);
    if (::fcntl(fd_, F_OFD_GETLK, &lock) != 0) {
        throw Error(file_.string() + ": cannot test run " + std::to_string(run) +
                    "'s writer lock: " + std::strerror(errno));
    }
    return lock.l_type != F_UNLCK;
}

}  // namespace sistr::store
