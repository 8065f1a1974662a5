#include "store_recorder.hpp"

#include <fstream>
#include <sstream>

#include "sistr/core/error.hpp"
#include "sistr/store/run_store.hpp"
#include "sistr/store/run_writer.hpp"

namespace sistr::experiments {
namespace {

std::string ReadText(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

StoreRecorder::StoreRecorder(const std::filesystem::path& store_file,
                             const std::filesystem::path& recording_dir)
    : recording_dir_(recording_dir) {
    store_ = std::make_unique<store::RunStore>(store_file, store::OpenMode::kCreateIfMissing);
    const store::RunDocuments documents{ReadText(recording_dir / "recording.json"),
                                        ReadText(recording_dir / "experiment.yaml"),
                                        ReadText(recording_dir / "scene.json")};
    writer_ = std::make_unique<store::RunWriter>(*store_, documents);
    writer_->DeclareScansFile();
    run_id_ = writer_->RunId();
}

StoreRecorder::~StoreRecorder() = default;

template <typename Write>
void StoreRecorder::Guarded(Write&& write) {
    const std::lock_guard lock(mutex_);
    if (!problem_.empty()) return;  // the store failed: the directory carries on alone
    try {
        write();
    } catch (const std::exception& e) {
        problem_ = std::string("the native store stopped recording: ") + e.what();
    }
}

void StoreRecorder::AppendGantry(const GantrySample& sample) {
    Guarded([&] { writer_->AppendGantry(sample); });
}

void StoreRecorder::AppendScan(double t, std::span<const std::int32_t> ranges,
                               std::span<const std::uint8_t> telegram) {
    Guarded([&] { writer_->AppendScan(t, ranges, telegram); });
}

void StoreRecorder::Finish(const PlannedRun& plan, const std::string& status) {
    Guarded([&] {
        for (const rig::LimitViolation& v : plan.violations)
            writer_->AppendEvent(v.t, "clip", v.Describe());
        for (const ObscurantChange& c : plan.obscurants) {
            const bool clear = c.obscurant.type == ObscurantType::kNone;
            writer_->AppendEvent(
                c.t_s, clear ? "smoke_off" : "smoke_on",
                clear ? "clear air"
                      : (c.obscurant.type == ObscurantType::kUniform
                             ? "uniform, visibility " + std::to_string(c.obscurant.visibility_m) +
                                   " m"
                             : "candle, fraction " + std::to_string(c.obscurant.candle_fraction)));
        }
        writer_->Close(status, ReadText(recording_dir_ / "recording.json"));
    });
}

std::string StoreRecorder::Problem() const {
    const std::lock_guard lock(mutex_);
    return problem_;
}

}  // namespace sistr::experiments
