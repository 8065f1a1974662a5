#pragma once
// How the store knows that a run's recorder is gone. Every RunWriter holds, for as long as it
// lives, a LivenessLock (sistr/core/liveness_lock.hpp: an open-file-description lock, dropped by
// the kernel when the process ends however it ends) on one byte of the file `<store>-writers`
// beside the store: the byte at offset = the run's id. So a run still marked "recording" whose
// byte nobody locks has no writer any more.
#include <filesystem>

#include "sistr/core/liveness_lock.hpp"

namespace sistr::store {

// `<store>-writers`, as SQLite names its `-wal` and `-shm` files beside the store.
inline std::filesystem::path WriterLockFile(const std::filesystem::path& store_file) {
    return std::filesystem::path(store_file.string() + "-writers");
}

}  // namespace sistr::store
