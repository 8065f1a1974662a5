#include "sistr/store/interchange.hpp"

#include <cstdint>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "sistr/core/error.hpp"
#include "sistr/recording/gantry_csv.hpp"
#include "sistr/recording/recorder_lock.hpp"
#include "sistr/recording/recording.hpp"
#include "sistr/recording/recording_metadata.hpp"
#include "sistr/recording/scans_csv.hpp"
#include "sistr/recording/scene.hpp"
#include "sistr/store/run_writer.hpp"

namespace sistr::store {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(file.string() + ": cannot open");
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void WriteText(const fs::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw Error(file.string() + ": cannot write");
}

// A file named by recording.json must stay inside the recording directory.
fs::path Inside(const fs::path& dir, const std::string& relative, const char* field) {
    return recording::PathInsideRecording(dir, relative, field);
}

// recording.json's run.<key> as a string, when the project wrote one.
std::string RunKey(const recording::RecordingMetadata& meta, const char* key) {
    const auto unknown = nlohmann::json::parse(meta.unknown_json);
    const auto run = unknown.find("run");
    if (run == unknown.end() || !run->is_object()) return "";
    const auto value = run->find(key);
    return value != run->end() && value->is_string() ? value->get<std::string>() : "";
}

std::string ExperimentName(const recording::RecordingMetadata& meta) {
    const std::string named = RunKey(meta, "experiment");
    return named.empty() ? "experiment.yaml" : named;
}

}  // namespace

LoadedRecording LoadRecording(const fs::path& dir) {
    LoadedRecording r;
    const recording::RecordingMetadata meta = recording::ReadRecordingMetadata(dir);
    r.documents.metadata_json = ReadText(dir / "recording.json");
    r.gantry = recording::ReadGantryCsv(dir / "gantry.csv");
    r.has_scans_file = fs::exists(dir / "scans.csv");
    if (r.has_scans_file) {
        r.scans = recording::ReadScansCsv(dir / "scans.csv", meta.sensor.BeamCount());
    }
    if (!meta.scene_path.empty()) {
        const fs::path scene = Inside(dir, meta.scene_path, "scene");
        recording::ReadScene(scene);  // throws naming the scene file and field
        r.documents.scene_json = ReadText(scene);
    }
    const fs::path experiment = Inside(dir, ExperimentName(meta), "run.experiment");
    if (fs::is_regular_file(experiment)) r.documents.experiment_text = ReadText(experiment);
    r.status = RunKey(meta, "status");
    if (r.status.empty()) r.status = "imported";
    // A directory whose recorder died says "running" for ever; its recorder.lock, held by no
    // process, tells. (recording.json itself is stored as it is.)
    if (r.status == "running" && recording::RecorderGone(dir)) r.status = "interrupted";
    return r;
}

std::int64_t StoreRecording(RunStore& store, const LoadedRecording& r) {
    store.BeginTransaction();
    try {
        // One transaction for the whole import: the writer's batches nest inside it.
        RunWriter writer(store, r.documents, WriterConfig{std::chrono::hours(24), SIZE_MAX});
        for (const GantrySample& sample : r.gantry) writer.AppendGantry(sample);
        if (r.has_scans_file) writer.DeclareScansFile();
        for (std::size_t s = 0; s < r.scans.Scans(); ++s) {
            writer.AppendScan(r.scans.t[s], r.scans.Row(s), {});
        }
        writer.Close(r.status);
        store.CommitTransaction();
        return writer.RunId();
    } catch (const Error&) {
        store.RollbackTransaction();
        throw;
    }
}

std::int64_t ImportRecording(RunStore& store, const fs::path& dir) {
    return StoreRecording(store, LoadRecording(dir));
}

void ExportRun(const RunStore& store, std::int64_t run, const fs::path& dir) {
    const RunDocuments documents = store.Documents(run);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw Error(dir.string() + ": cannot create the recording directory: " + ec.message());
    // Written as stored, then rewritten by the project's writer: checked, and in its canonical
    // form.
    WriteText(dir / "recording.json", documents.metadata_json);
    const recording::RecordingMetadata meta = recording::ReadRecordingMetadata(dir);
    recording::WriteRecordingMetadata(dir, meta);

    recording::GantryCsvWriter gantry(dir / "gantry.csv");
    for (const GantrySample& sample : store.Gantry(run)) gantry.Append(sample);
    gantry.Flush();
    if (store.HasScansFile(run)) {
        const StoredScans scans = store.Scans(run);
        recording::ScansCsvWriter writer(dir / "scans.csv", scans.table.beams);
        for (std::size_t s = 0; s < scans.table.Scans(); ++s) {
            writer.Append(scans.table.t[s], scans.table.Row(s));
        }
        writer.Flush();
    }
    if (!meta.scene_path.empty() && !documents.scene_json.empty()) {
        const fs::path scene = Inside(dir, meta.scene_path, "scene");
        fs::create_directories(scene.parent_path());
        WriteText(scene, documents.scene_json);
    }
    if (!documents.experiment_text.empty()) {
        WriteText(Inside(dir, ExperimentName(meta), "run.experiment"), documents.experiment_text);
    }
}

}  // namespace sistr::store
