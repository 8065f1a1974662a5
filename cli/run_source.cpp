#include "run_source.hpp"

#include <unistd.h>

#include <cstdlib>
#include <iostream>

#include "sistr/core/error.hpp"
#include "sistr/store/interchange.hpp"
#include "sistr/store/run_store.hpp"

namespace sistr::cli {

std::string StorePath(const std::string& option, const std::filesystem::path& default_dir) {
    if (!option.empty()) return option;
    const char* env = std::getenv("SISTR_STORE");
    if (env != nullptr && *env != '\0') return env;
    return default_dir == "." ? std::string("runs.sqlite") : (default_dir / "runs.sqlite").string();
}

void PrintStoreNotes(const store::RunStore& store) {
    for (const std::string& note : store.Notes()) std::cerr << "note: " << note << '\n';
}

RunSource::RunSource(const std::string& run, const std::string& store_option) {
    if (std::filesystem::is_directory(run)) {
        dir_ = run;
        return;
    }
    const std::string store_file = StorePath(store_option);
    if (!std::filesystem::exists(store_file)) {
        throw Error("'" + run + "' is not a recording directory, and there is no store " +
                    store_file + " to look it up in (--store PATH or $SISTR_STORE)");
    }
    const store::RunStore store(store_file, store::OpenMode::kExistingOnly);
    PrintStoreNotes(store);
    const auto id = store.FindRun(run);
    if (!id)
        throw Error("'" + run + "' is neither a recording directory nor a run of " + store_file);
    dir_ = std::filesystem::temp_directory_path() /
           ("sistr-run-" + std::to_string(*id) + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    temporary_ = true;
    store::ExportRun(store, *id, dir_);
}

RunSource::RunSource(RunSource&& other) noexcept
    : dir_(std::move(other.dir_)), temporary_(other.temporary_) {
    other.temporary_ = false;
}

RunSource::~RunSource() {
    if (!temporary_) return;
    std::error_code ignored;  // a leftover temporary export harms nothing
    std::filesystem::remove_all(dir_, ignored);
}

}  // namespace sistr::cli
