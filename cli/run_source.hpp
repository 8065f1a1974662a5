#pragma once
// A run named on the command line for an analysis: a recording directory as it is, or a run of
// the native store (its id or name) exported to a temporary directory while the command runs.
#include <filesystem>
#include <string>

namespace sistr::store {
class RunStore;
}

namespace sistr::cli {

// --store PATH, else $SISTR_STORE, else runs.sqlite in `default_dir`.
std::string StorePath(const std::string& option, const std::filesystem::path& default_dir = ".");

// Each of the store's notes (a read-only store, runs shown interrupted but not marked) on stderr,
// "note: ...", so that stdout stays what the command prints.
void PrintStoreNotes(const store::RunStore& store);

class RunSource {
  public:
    // Throws sistr::Error when `run` is neither a directory nor a run of the store.
    RunSource(const std::string& run, const std::string& store_option);
    ~RunSource();  // removes the temporary export
    RunSource(RunSource&& other) noexcept;
    RunSource(const RunSource&) = delete;
    RunSource& operator=(const RunSource&) = delete;

    const std::filesystem::path& Dir() const { return dir_; }

  private:
    std::filesystem::path dir_;
    bool temporary_ = false;
};

}  // namespace sistr::cli
