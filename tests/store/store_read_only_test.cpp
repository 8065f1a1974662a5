// A store this process may not write (another user's store, a read-only mount, a copy on a CD)
// that holds a run still marked "recording" whose recorder is gone: `sistr runs`, `export` and
// `report` open it, show the run interrupted, say on stderr that the file could not be marked,
// and change no byte of it. The permissions are real: the files (and their directory) made
// read-only with chmod, and, run as root, whom chmod does not stop, the commands run as nobody
// (setpriv), to whom the root-owned files are read-only.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "sistr/store/run_store.hpp"
#include "sistr/store/run_writer.hpp"
#include "store_test_support.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr const char* kSetpriv = "/usr/bin/setpriv";
constexpr const char* kNobody = "65534";

// `sistr ARGS...` as a user the store's permissions bind: this one, or nobody when this is root.
CommandResult RunSistrUnprivileged(const std::vector<std::string>& args) {
    std::vector<std::string> argv;
    if (::geteuid() == 0) {
        argv = {kSetpriv, std::string("--reuid=") + kNobody, std::string("--regid=") + kNobody,
                "--clear-groups"};
    }
    argv.push_back(SISTR_CLI_PATH);
    argv.insert(argv.end(), args.begin(), args.end());
    return RunCommand(argv);
}

// Empty when read-only permissions bind the commands here, else why not (the test is skipped).
std::string WhyPermissionsCannotBind() {
    if (::geteuid() != 0) return "";
    if (::access(kSetpriv, X_OK) != 0)
        return std::string("running as root, and ") + kSetpriv + " is absent to run as nobody";
    if (RunSistrUnprivileged({"runs", "--help"}).status != 0)
        return std::string("running as root, and nobody cannot run ") + SISTR_CLI_PATH;
    return "";
}

void MakeReadOnly(const fs::path& dir) {
    for (const auto& entry : fs::directory_iterator(dir))
        fs::permissions(entry.path(),
                        fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                             fs::perms::group_exec | fs::perms::others_read |
                             fs::perms::others_exec);
}

void MakeWritable(const fs::path& dir) {
    fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add);
    for (const auto& entry : fs::directory_iterator(dir))
        fs::permissions(entry.path(), fs::perms::owner_write, fs::perm_options::add);
}

// Every file of `dir` with its bytes.
std::vector<std::pair<std::string, std::string>> Snapshot(const fs::path& dir) {
    std::vector<std::pair<std::string, std::string>> files;
    for (const auto& entry : fs::directory_iterator(dir))
        files.emplace_back(entry.path().filename().string(), FileBytes(entry.path()));
    std::sort(files.begin(), files.end());
    return files;
}

// A directory anyone may write, for what the unprivileged commands write.
fs::path OutputDir(const TempDir& tmp) {
    const fs::path out = tmp / "out";
    fs::create_directories(out);
    fs::permissions(out, fs::perms::all);
    return out;
}

class ReadOnlyStore : public ::testing::Test {
  protected:
    void SetUp() override {
        const std::string why = WhyPermissionsCannotBind();
        if (!why.empty()) GTEST_SKIP() << why;
        // Whatever the umask: nobody reaches the store, as anyone reaches another's.
        fs::permissions(tmp_.Path(), fs::perms::owner_all | fs::perms::group_read |
                                         fs::perms::group_exec | fs::perms::others_read |
                                         fs::perms::others_exec);
    }
    void TearDown() override {
        if (fs::exists(store_dir_)) MakeWritable(store_dir_);  // so that TempDir can remove it
    }

    // `sistr runs` on the read-only store: the columns of run `name`'s row (id, name, status,
    // started, gantry, scans, events; empty when it is not listed), and its stderr.
    std::pair<std::vector<std::string>, std::string> ListedRow(const std::string& name) {
        const auto runs = RunSistrUnprivileged({"runs", "--store", store_.string()});
        EXPECT_EQ(runs.status, 0) << runs.err;
        std::istringstream lines(runs.out);
        for (std::string line; std::getline(lines, line);) {
            std::istringstream words(line);
            std::vector<std::string> columns;
            for (std::string word; words >> word;) columns.push_back(word);
            if (columns.size() == 7 && columns[1] == name) return {columns, runs.err};
        }
        ADD_FAILURE() << "no run " << name << " in:\n" << runs.out << runs.err;
        return {{}, runs.err};
    }

    // store_kill_writer recording into store_, SIGKILLed after three commits: its run stays
    // "recording", its commits in the -wal beside the -shm.
    void KillAWriterMidRun() {
        fs::create_directories(store_dir_);
        ChildProcess writer({SISTR_STORE_KILL_WRITER, store_.string()});
        ASSERT_TRUE(writer.ReadLine(10s).has_value()) << writer.DrainStderr();
        for (int commits = 0; commits < 3; ++commits) {
            const auto line = writer.ReadLine(10s);
            ASSERT_TRUE(line.has_value() && line->rfind("committed ", 0) == 0)
                << line.value_or("(nothing)") << writer.DrainStderr();
            committed_ = std::stoull(line->substr(10));
        }
        writer.Signal(SIGKILL);
        ASSERT_EQ(writer.Wait(10s), -SIGKILL);
        ASSERT_GT(fs::file_size(store_.string() + "-wal"), 0u) << "the commits are in the WAL";
    }

    // A run "abandoned" of 20 gantry samples whose writer went without closing it, in a store then
    // closed cleanly (its -wal checkpointed, no -wal or -shm left).
    void AbandonARun() {
        fs::create_directories(store_dir_);
        store::RunStore store(store_);
        auto writer = std::make_unique<store::RunWriter>(
            store, store::RunDocuments{MinimalMetadataJson("abandoned"), "", ""});
        GantrySample sample;
        for (int i = 0; i < 20; ++i) {
            sample.t = 0.01 * i;
            writer->AppendGantry(sample);
        }
        writer->Flush();
        writer.reset();  // gone without Close, its lock dropped, the run still "recording"
    }

    TempDir tmp_{"store-read-only"};
    std::size_t committed_ = 0;  // gantry samples the killed writer reported committed
    fs::path store_dir_ = tmp_ / "store";
    fs::path store_ = store_dir_ / "runs.sqlite";
};

// SIGKILLed mid-run: its -wal holds the commits, its -shm is beside it; the files are then
// read-only and so is their directory. SQLite's read-only connection reads every commit.
TEST_F(ReadOnlyStore, AKilledRecordersRunIsListedAndExportedInterruptedAndNoByteOfTheStoreChanges) {
    ASSERT_NO_FATAL_FAILURE(KillAWriterMidRun());
    MakeReadOnly(store_dir_);
    const auto before = Snapshot(store_dir_);

    const auto [row, notes] = ListedRow("killed");
    ASSERT_EQ(row.size(), 7u);
    EXPECT_EQ(row[2], "interrupted");
    EXPECT_GE(std::stoull(row[4]), committed_) << "the gantry samples committed in the WAL";
    EXPECT_NE(notes.find("note: " + store_.string() + ": opened read-only ("), std::string::npos)
        << notes;
    EXPECT_NE(notes.find("run 1 (killed) lost its recorder"), std::string::npos) << notes;
    EXPECT_NE(notes.find("the read-only file still says recording"), std::string::npos) << notes;

    const fs::path out = OutputDir(tmp_) / "killed";
    const auto exported = RunSistrUnprivileged(
        {"export", "killed", "--out", out.string(), "--store", store_.string()});
    ASSERT_EQ(exported.status, 0) << exported.err;
    EXPECT_EQ(RunField(out, "status"), "interrupted");
    const std::string message = RunField(out, "message");
    EXPECT_NE(message.find("no process held its writer lock"), std::string::npos) << message;
    EXPECT_NE(message.find("the store is read-only"), std::string::npos) << message;
    EXPECT_GT(GantryRows(out), 0u);

    EXPECT_EQ(Snapshot(store_dir_), before) << "a read-only store is not written";
    // Writable again, the store marks the run as it always did.
    MakeWritable(store_dir_);
    EXPECT_EQ(store::RunStore(store_, store::OpenMode::kExistingOnly).Summary(1).status,
              "interrupted");
}

// The same store copied without its -shm into a read-only place: SQLite reads the -wal's commits
// only through a -shm, and none can be made beside it, so the store is read from a temporary copy
// (removed when the command ends), every commit in it.
TEST_F(ReadOnlyStore, AWalWithCommitsButNoWalIndexIsReadFromATemporaryCopyWithEveryCommit) {
    ASSERT_NO_FATAL_FAILURE(KillAWriterMidRun());
    fs::remove(store_.string() + "-shm");
    MakeReadOnly(store_dir_);
    const auto before = Snapshot(store_dir_);

    const auto [row, notes] = ListedRow("killed");
    ASSERT_EQ(row.size(), 7u);
    EXPECT_EQ(row[2], "interrupted");
    EXPECT_GE(std::stoull(row[4]), committed_) << "the gantry samples committed in the WAL";
    const std::string copied = "read from a copy in ";
    const auto at = notes.find(copied);
    ASSERT_NE(at, std::string::npos) << notes;
    const fs::path copy =
        notes.substr(at + copied.size(), notes.find(')', at) - at - copied.size());
    EXPECT_FALSE(fs::exists(copy)) << copy << " is removed when the command ends";
    EXPECT_EQ(Snapshot(store_dir_), before) << "a read-only store is not written";
}

// Closed cleanly after its writer was gone (no -wal, no -shm left) and then made read-only with
// its directory: no -shm can be made, so the file is read as it is (immutable). The report of
// the run says interrupted; a write is refused naming the file.
TEST_F(ReadOnlyStore, AStoreWithNoWalIndexInAReadOnlyDirectoryIsReportedAndRefusesWrites) {
    AbandonARun();
    ASSERT_FALSE(fs::exists(store_.string() + "-shm"));
    MakeReadOnly(store_dir_);
    const auto before = Snapshot(store_dir_);

    const auto [row, notes] = ListedRow("abandoned");
    ASSERT_EQ(row.size(), 7u);
    EXPECT_EQ(row[2], "interrupted");
    EXPECT_EQ(row[4], "20");
    EXPECT_NE(notes.find("runs.sqlite-shm beside it, and none can be made: read as it is"),
              std::string::npos)
        << notes;

    const fs::path report = OutputDir(tmp_) / "report";
    const auto reported = RunSistrUnprivileged(
        {"report", "abandoned", "--store", store_.string(), "--out", report.string()});
    ASSERT_EQ(reported.status, 0) << reported.err;
    EXPECT_NE(reported.err.find("run 1 (abandoned) lost its recorder"), std::string::npos)
        << reported.err;
    EXPECT_NE(ReadText(report / "report.html").find("interrupted"), std::string::npos);

    const auto imported = RunSistrUnprivileged(
        {"import", WriteProjectRecording(OutputDir(tmp_) / "r", 5, 20, 5).string(), "--store",
         store_.string()});
    EXPECT_EQ(imported.status, 1);
    EXPECT_NE(imported.err.find(store_.string() + ": cannot write to it: the store is read-only"),
              std::string::npos)
        << imported.err;
    EXPECT_EQ(Snapshot(store_dir_), before) << "a read-only store is not written";
}

// The writers' lock file unreadable: whether the recorder lives cannot be told, so the run is
// shown as the file says, recording, and a note says why.
TEST_F(ReadOnlyStore, ARunWhoseLockFileCannotBeReadIsShownRecordingWithANoteSayingWhy) {
    AbandonARun();
    MakeReadOnly(store_dir_);
    fs::permissions(store_.string() + "-writers", fs::perms::none);

    const auto [row, notes] = ListedRow("abandoned");
    ASSERT_EQ(row.size(), 7u);
    EXPECT_EQ(row[2], "recording");
    EXPECT_NE(notes.find("cannot be told, so they are shown as recording: " + store_.string() +
                         "-writers: cannot read the lock file"),
              std::string::npos)
        << notes;
}

}  // namespace
}  // namespace sistr::testing
