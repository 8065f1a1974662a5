// The logger's stream: decoding, drop counting and timestamps (lms_logger.hpp).
#include "sistr/sensor/lms_logger.hpp"

#include <cmath>

#include "lms_scan_assembler.hpp"
#include "sistr/sensor/lms_measuring_mode.hpp"

namespace sistr::sensor {
namespace {

constexpr std::int64_t kIndexModulus = 256;  // the real-time index is one byte

}  // namespace

bool LmsLogger::IsScanTelegram(std::uint8_t code) const {
    return code == kLmsMeasuredValues || code == kLmsMeanValues || code == kLmsSubRangeValues ||
           code == kLmsMeanSubRangeValues;
}

std::vector<std::uint8_t> LmsLogger::PollRequest() const {
    if (config_.output.mode == LmsOutputMode::kAllValues) return {kLmsScanRequest, 0x01};
    return EncodeOnRequest(config_.output);
}

bool LmsLogger::NothingMeasuredYet(const MeasuredValues& scan) const {
    // Polled before its first scan (or right after a variant change) the unit answers every
    // value "not valid": no scan to deliver.
    const LmsMeasuringMode* mode = FindMeasuringMode(handshake_.config.measuring_mode);
    const std::uint16_t not_valid = mode != nullptr ? mode->RangeMask() : kLmsNotValid;
    for (const std::uint16_t v : scan.values) {
        if (v != not_valid) return false;
    }
    return true;
}

LmsLoggerCounters LmsLogger::Counters() const {
    LmsLoggerCounters c = counters_;
    c.stream = decoder_.Counters();
    return c;
}

LmsRunEnd LmsLogger::Run(const ScanCallback& on_scan, std::uint64_t max_scans,
                         double idle_timeout_s) {
    std::vector<std::uint8_t> buffer(4096);
    double last_telegram_s = Now();
    const std::uint64_t start_scans = counters_.scans;
    // Polling: one request outstanding at a time, re-sent when its reply is late.
    const std::vector<std::uint8_t> poll = config_.on_request
                                               ? EncodeTelegram(kLmsDeviceAddress, PollRequest())
                                               : std::vector<std::uint8_t>{};
    bool waiting = false;
    double asked_s = 0.0;
    while (!stop_) {
        if (max_scans > 0 && counters_.scans - start_scans >= max_scans)
            return LmsRunEnd::kScanCount;
        if (!poll.empty() && (!waiting || Now() - asked_s > config_.reply_timeout_s)) {
            link_->Write(poll);
            waiting = true;
            asked_s = Now();
        }
        const std::size_t n = link_->Read(buffer, waiting ? 0.005 : 0.05);
        decoder_.Feed(std::span(buffer).first(n));
        LmsEvent event;
        while (decoder_.Next(event)) {
            if (event.kind != LmsEventKind::kTelegram) continue;
            // Polling, replies come whether or not the unit measures: only a new scan counts.
            if (poll.empty()) last_telegram_s = Now();
            if (!IsScanTelegram(event.payload[0]) || !assembler_) {
                ++counters_.other_telegrams;
                continue;
            }
            waiting = false;  // the poll's reply (a streamed telegram changes nothing)
            MeasuredValues scan;
            const auto result = assembler_->Add(event.payload, scan);
            if (result == detail::LmsScanAssembler::Result::kMalformed) ++counters_.malformed_scans;
            if (result == detail::LmsScanAssembler::Result::kIncomplete) ++counters_.dropped_scans;
            if (result != detail::LmsScanAssembler::Result::kScan) continue;
            if (!poll.empty() && NothingMeasuredYet(scan)) continue;
            if (!poll.empty() && scan.real_time_index) {
                // Asked again before the unit measured a new scan: the same one.
                if (last_polled_index_ == scan.real_time_index) continue;
                last_polled_index_ = scan.real_time_index;
            }
            last_telegram_s = Now();
            Deliver(scan, event.payload, on_scan);
            if (max_scans > 0 && counters_.scans - start_scans >= max_scans)
                return LmsRunEnd::kScanCount;
        }
        if (Now() - last_telegram_s > idle_timeout_s) return LmsRunEnd::kSilent;
    }
    return LmsRunEnd::kStopped;
}

void LmsLogger::Deliver(const MeasuredValues& values, std::span<const std::uint8_t> payload,
                        const ScanCallback& on_scan) {
    const double arrival_s = Now();
    const double wire_s = SerialSeconds(payload.size() + kLmsFrameOverhead, handshake_.baud);
    LmsScanInfo info;
    // The CRC passed, so re-framing the payload gives back the bytes that arrived.
    info.telegram = EncodeTelegram(kLmsHostAddress, payload);
    info.arrival_s = arrival_s;
    info.real_time_index = values.real_time_index;
    info.status = values.status;
    info.millimetres = values.millimetres;
    info.measuring_mode = handshake_.config.measuring_mode;
    MeasuredScan scan;
    if (values.real_time_index) {
        const std::int64_t index = *values.real_time_index;
        std::int64_t sweep = 0;
        if (!last_sweep_) {
            sweep = index;
            if (config_.anchor.kind == LmsAnchor::Kind::kRunTime && config_.unwrap_by_arrival) {
                const double expected = (arrival_s - wire_s - config_.anchor.sweep0_t_s) * 75.0;
                const double wraps =
                    std::round((expected - static_cast<double>(index)) / kIndexModulus);
                sweep += kIndexModulus * static_cast<std::int64_t>(std::max(0.0, wraps));
            }
            first_sweep_ = sweep;
            first_anchor_t_s_ = config_.anchor.kind == LmsAnchor::Kind::kRunTime
                                    ? config_.anchor.sweep0_t_s + static_cast<double>(sweep) / 75.0
                                    : arrival_s - wire_s;
        } else {
            std::int64_t step =
                ((index - *last_sweep_) % kIndexModulus + kIndexModulus) % kIndexModulus;
            if (config_.unwrap_by_arrival) {
                const double expected = (arrival_s - last_arrival_s_) * 75.0;
                const double wraps =
                    std::round((expected - static_cast<double>(step)) / kIndexModulus);
                step += kIndexModulus * static_cast<std::int64_t>(std::max(0.0, wraps));
            }
            sweep = *last_sweep_ + step;
            // Sweeps between delivered scans: a merged partial scan spans a whole scan.
            const int per_scan = config_.output.mode == LmsOutputMode::kPartialScans
                                     ? 100 / handshake_.variant.resolution_cdeg
                                     : SweepsPerTelegram(config_.output, handshake_.variant);
            if (step > per_scan)
                counters_.dropped_scans += static_cast<std::uint64_t>(step / per_scan - 1);
        }
        last_sweep_ = sweep;
        info.sweep = sweep;
        scan.t_s = first_anchor_t_s_ + static_cast<double>(sweep - first_sweep_) / 75.0;
    } else {
        // No index: the scan was taken when its telegram began to leave the unit.
        scan.t_s = arrival_s - wire_s;
    }
    last_arrival_s_ = arrival_s;
    scan.values = values.values;  // the assembler kept the mode's range bits
    ++counters_.scans;
    if (on_scan) on_scan(scan, info);
}

}  // namespace sistr::sensor
