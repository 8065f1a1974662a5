#include "store_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <system_error>

#include "sistr/core/error.hpp"

namespace sistr::store {
namespace {

// What SQLite answers when it may not write the file, its directory or the WAL's files.
bool CannotWrite(int rc) {
    const int primary = rc & 0xff;
    return primary == SQLITE_READONLY || primary == SQLITE_CANTOPEN;
}

// The first read is where SQLite opens, or fails to open or make, the WAL's -shm.
int FirstRead(sqlite3* db) {
    return sqlite3_exec(db, "SELECT count(*) FROM sqlite_master", nullptr, nullptr, nullptr);
}

std::filesystem::path DirectoryOf(const std::filesystem::path& file) {
    return file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
}

std::string WhyNotWritable(const std::filesystem::path& file) {
    if (::access(file.c_str(), W_OK) != 0)
        return std::string("the file is not writable: ") + std::strerror(errno);
    const std::filesystem::path dir = DirectoryOf(file);
    if (::access(dir.c_str(), W_OK) != 0) {
        return "its directory " + dir.string() + " is not writable: " + std::strerror(errno);
    }
    return "SQLite could open it for reading only";
}

// file:PATH?QUERY with every byte but RFC 3986's unreserved ones and '/' percent-encoded, so a
// path holding '?', '#' or '%' stays the path.
std::string Uri(const std::filesystem::path& file, const char* query) {
    std::string uri = "file:";
    for (const unsigned char c : std::filesystem::absolute(file).string()) {
        if (std::isalnum(c) != 0 || std::strchr("/-._~", c) != nullptr) {
            uri += static_cast<char>(c);
        } else {
            char hex[4];
            std::snprintf(hex, sizeof(hex), "%%%02X", c);
            uri += hex;
        }
    }
    return uri + "?" + query;
}

// A connection that answers its first read, else nullptr with `rc` SQLite's code.
sqlite3* OpenReadable(const std::string& name, int flags, int& rc) {
    sqlite3* db = nullptr;
    rc = sqlite3_open_v2(name.c_str(), &db, flags, nullptr);
    if (rc == SQLITE_OK) rc = FirstRead(db);
    if (rc == SQLITE_OK) return db;
    sqlite3_close(db);
    return nullptr;
}

bool WalHoldsCommits(const std::filesystem::path& file) {
    std::error_code error;
    const auto size = std::filesystem::file_size(file.string() + "-wal", error);
    return !error && size > 0;
}

// SQLite reads the commits of a write-ahead log only through a -shm; immutable=1 would show the
// store as it was before them. So the store and its -wal are copied where a -shm can be made.
OpenedStoreFile OpenCopy(const std::filesystem::path& file, const std::string& why) {
    static std::atomic<int> copies{0};
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() /
        ("sistr-store-copy-" + std::to_string(::getpid()) + "-" + std::to_string(copies++));
    const std::filesystem::path copy = dir / file.filename();
    std::error_code error;
    std::filesystem::create_directories(dir, error);
    if (!error) std::filesystem::copy_file(file, copy, error);
    if (!error) std::filesystem::copy_file(file.string() + "-wal", copy.string() + "-wal", error);
    int rc = SQLITE_OK;
    sqlite3* db =
        error ? nullptr
              : OpenReadable(Uri(copy, "mode=ro"), SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, rc);
    if (db == nullptr) {
        const std::string failure = error ? error.message() : std::string(sqlite3_errstr(rc));
        std::filesystem::remove_all(dir, error);
        throw Error(file.string() + ": read-only (" + why + "), and its write-ahead log " +
                    file.string() + "-wal holds commits that SQLite reads only through " +
                    file.string() + "-shm, which is missing and cannot be made here; a copy in " +
                    dir.string() + " failed too (" + failure +
                    "): copy the store with its -wal into a writable directory and open the copy");
    }
    return {db,
            why +
                "; its -wal holds commits and no -shm can be made beside it: read from a copy in " +
                dir.string(),
            dir};
}

}  // namespace

OpenedStoreFile OpenStoreFile(const std::filesystem::path& file, bool create) {
    if (!create && ::access(file.c_str(), R_OK) != 0) {
        throw Error(file.string() + ": cannot read the store: " + std::strerror(errno));
    }
    sqlite3* db = nullptr;
    int rc = sqlite3_open_v2(file.c_str(), &db,
                             SQLITE_OPEN_READWRITE | (create ? SQLITE_OPEN_CREATE : 0), nullptr);
    if (rc == SQLITE_OK) rc = FirstRead(db);
    // Not a database, or corrupt: the caller's integrity check says which.
    if (rc != SQLITE_OK && !CannotWrite(rc)) return {db, "", {}};
    if (rc == SQLITE_OK && sqlite3_db_readonly(db, "main") == 0) return {db, "", {}};
    if (create) {
        const std::string message = sqlite3_errmsg(db);
        sqlite3_close(db);
        throw Error(file.string() + ": cannot create the store: " + message);
    }
    // SQLite fell back to reading only (the file is not writable), or could not make the -shm.
    if (rc == SQLITE_OK) return {db, WhyNotWritable(file), {}};
    sqlite3_close(db);
    const std::string why = WhyNotWritable(file);
    constexpr int kReadOnlyUri = SQLITE_OPEN_READONLY | SQLITE_OPEN_URI;
    if (sqlite3* read_only = OpenReadable(Uri(file, "mode=ro"), kReadOnlyUri, rc))
        return {read_only, why, {}};
    if (WalHoldsCommits(file)) return OpenCopy(file, why);
    if (sqlite3* immutable = OpenReadable(Uri(file, "mode=ro&immutable=1"), kReadOnlyUri, rc))
        return {immutable,
                why + "; no " + file.filename().string() +
                    "-shm beside it, and none can be made: read as it is",
                {}};
    throw Error(file.string() + ": cannot open the store for reading (" + why +
                "): " + sqlite3_errstr(rc));
}

}  // namespace sistr::store
