#pragma once
// Whether a recording directory's recorder is still alive. While `sistr run` records into DIR it
// holds a LivenessLock (sistr/core/liveness_lock.hpp: dropped by the kernel when the process ends,
// however it ends) on byte 0 of DIR/recorder.lock, and it deletes the file once the final
// recording.json is written. A directory whose recording.json still says run.status "running"
// and whose recorder.lock is there but locked by nobody was left by a recorder that died
// (SIGKILL, a crash, a power cut): its run was interrupted.
#include <filesystem>
#include <memory>

namespace sistr {
class LivenessLock;
}

namespace sistr::recording {

inline constexpr const char* kRecorderLockFileName = "recorder.lock";

// The recorder's side: locks DIR/recorder.lock for the object's lifetime; Release() (after the
// final recording.json) unlocks it and removes the file. Throws sistr::Error naming the file.
class RecorderLock {
  public:
    explicit RecorderLock(const std::filesystem::path& recording_dir);
    ~RecorderLock();  // unlocks, leaving the file: the run did not finish
    RecorderLock(const RecorderLock&) = delete;
    RecorderLock& operator=(const RecorderLock&) = delete;
    void Release();

  private:
    std::filesystem::path file_;
    std::unique_ptr<LivenessLock> lock_;
};

// The reader's side: true when DIR/recorder.lock exists and no process holds it. False when the
// file is absent (a finished run, or a directory another tool wrote) or held (recording now).
bool RecorderGone(const std::filesystem::path& recording_dir);

}  // namespace sistr::recording
