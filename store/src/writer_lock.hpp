#pragma once
// How the store knows that a run's recorder is gone. Every RunWriter holds, for as long as it
// lives, an open-file-description lock (Linux F_OFD_SETLK) on one byte of the file
// `<store>-writers` beside the store: the byte at offset = the run's id. The kernel releases the
// lock when the last descriptor of that open file is closed, and it closes a process's
// descriptors when the process ends, however it ends (exit, crash, SIGKILL); after a power cut
// no lock exists at all. So a run still marked "recording" whose byte nobody locks has no writer
// any more. A PID in the store would not do: PIDs are reused, and another process could hold a
// dead recorder's PID.
//
// OFD locks rather than POSIX F_SETLK locks: those belong to the process, so a second RunStore in
// the writer's own process would see its lock as free, and closing any descriptor of the file
// would drop them all. The descriptor is O_CLOEXEC: a child the recorder starts does not keep
// the lock alive after the recorder dies.
#include <cstdint>
#include <filesystem>

namespace sistr::store {

// `<store>-writers`, as SQLite names its `-wal` and `-shm` files beside the store.
std::filesystem::path WriterLockFile(const std::filesystem::path& store_file);

// The lock a RunWriter holds on its run.
class WriterLock {
  public:
    // Creates the lock file when missing and locks run `run`'s byte. Throws sistr::Error naming
    // the lock file when it cannot be opened, or when another writer already holds that byte.
    WriterLock(const std::filesystem::path& store_file, std::int64_t run);
    ~WriterLock();  // releases the lock
    WriterLock(const WriterLock&) = delete;
    WriterLock& operator=(const WriterLock&) = delete;

  private:
    int fd_ = -1;
};

// Looks at the locks of one store's writers.
class WriterLockProbe {
  public:
    // A missing lock file means nobody writes: no writer ever locked a run of this store. Throws
    // sistr::Error when the file exists but cannot be opened.
    explicit WriterLockProbe(const std::filesystem::path& store_file);
    ~WriterLockProbe();
    WriterLockProbe(const WriterLockProbe&) = delete;
    WriterLockProbe& operator=(const WriterLockProbe&) = delete;

    // True while a live writer (in any process, this one included) holds run `run`'s lock.
    bool WriterAlive(std::int64_t run) const;

  private:
    std::filesystem::path file_;
    int fd_ = -1;
};

}  // namespace sistr::store
