#include "sistr/recording/recorder_lock.hpp"

#include <system_error>

#include "sistr/core/liveness_lock.hpp"

namespace sistr::recording {

RecorderLock::RecorderLock(const std::filesystem::path& dir)
    : file_(dir / kRecorderLockFileName), lock_(std::make_unique<LivenessLock>(file_, 0)) {}

RecorderLock::~RecorderLock() = default;

void RecorderLock::Release() {
    if (!lock_) return;
    // Removed while still locked: a reader never finds the file unlocked beside a finished run.
    std::error_code ignored;  // a leftover file beside a final recording.json misleads no one
    std::filesystem::remove(file_, ignored);
    lock_.reset();
}

bool RecorderGone(const std::filesystem::path& dir) {
    const std::filesystem::path file = dir / kRecorderLockFileName;
    std::error_code error;
    if (!std::filesystem::exists(file, error)) return false;
    return !LivenessProbe(file).Held(0);
}

}  // namespace sistr::recording
