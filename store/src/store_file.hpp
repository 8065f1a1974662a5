#pragma once
// How the store's SQLite file is opened: for reading and writing whenever this process may write
// it, else for reading only, so that another user's store, a read-only mount or a copy on a CD
// can still be listed, exported and reported:
// - the file or its directory not writable, with the WAL index (`STORE-shm`) beside it or
//   creatable: SQLite's read-only connection, which sees every commit, a live writer's too;
// - no `STORE-shm` and none can be made (a read-only directory), and no write-ahead log holding
//   commits: `immutable=1`, which reads the file as it is, without locks. Nobody is writing it
//   then: a writer would have made the `-shm`;
// - a write-ahead log holding commits but no `-shm` and none possible: the store and its `-wal`
//   copied into a temporary directory and the copy read. SQLite reads those commits only through
//   a `-shm`; immutable would show the store as it was before them.
#include <sqlite3.h>

#include <filesystem>
#include <string>

namespace sistr::store {

struct OpenedStoreFile {
    sqlite3* db = nullptr;           // the caller closes it
    std::string read_only_because;   // empty when opened for writing
    std::filesystem::path copy_dir;  // the temporary copy read, which the caller removes; or empty
};

// `create`: the file is missing and may be made (then it is opened for writing or not at all).
// Throws sistr::Error naming the file when it can be opened neither way.
OpenedStoreFile OpenStoreFile(const std::filesystem::path& file, bool create);

}  // namespace sistr::store
