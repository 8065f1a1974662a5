#pragma once
// A lock that says "the process holding it is alive": an open-file-description lock (Linux
// F_OFD_SETLK) on one byte of a file. The kernel releases it when the last descriptor of that
// open file is closed, and it closes every descriptor of a process that ends, however it ends
// (exit, crash, SIGKILL); after a power cut or a reboot no lock exists at all. So a byte that
// nobody locks means its holder is gone. A PID written down would not do: PIDs are reused.
//
// OFD locks rather than POSIX F_SETLK locks: those belong to the process, so a second look from
// the holder's own process would see the byte unlocked, and closing any descriptor of the file
// would drop them all. Descriptors are O_CLOEXEC: a child the holder starts does not keep the
// lock alive after the holder dies.
#include <cstdint>
#include <filesystem>

namespace sistr {

class LivenessLock {
  public:
    // Creates `file` when missing and locks byte `byte` (>= 0) for writing. Throws sistr::Error
    // naming the file and the byte when it cannot be opened, or when another holder has the byte.
    LivenessLock(const std::filesystem::path& file, std::int64_t byte);
    ~LivenessLock();  // releases the lock
    LivenessLock(const LivenessLock&) = delete;
    LivenessLock& operator=(const LivenessLock&) = delete;

  private:
    int fd_ = -1;
};

// Looks at the locks of one file, for any number of bytes.
class LivenessProbe {
  public:
    // A missing file means nobody holds any byte of it. Throws sistr::Error when the file exists
    // but cannot be opened.
    explicit LivenessProbe(const std::filesystem::path& file);
    ~LivenessProbe();
    LivenessProbe(const LivenessProbe&) = delete;
    LivenessProbe& operator=(const LivenessProbe&) = delete;

    // True while a live holder (in any process, this one included) has byte `byte` locked.
    bool Held(std::int64_t byte) const;

  private:
    std::filesystem::path file_;
    int fd_ = -1;
};

}  // namespace sistr
