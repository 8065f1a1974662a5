#include "sistr/sensor/lms_device.hpp"

#include <algorithm>
#include <string>

#include "lms_output_composer.hpp"
#include "sistr/core/error.hpp"
#include "sistr/sensor/lms_measuring_mode.hpp"

namespace sistr::sensor {

LmsDevice::LmsDevice(LmsDeviceConfig config)
    : device_config_(std::move(config)),
      baud_(device_config_.power_on_baud),
      angle_deg_(static_cast<std::uint16_t>(device_config_.variant.fov_deg)),
      resolution_cdeg_(static_cast<std::uint16_t>(device_config_.variant.resolution_cdeg)),
      composer_(std::make_unique<detail::LmsOutputComposer>()) {
    if (!device_config_.variant.Valid()) {
        throw Error("LMS emulator: variant " + std::to_string(device_config_.variant.fov_deg) +
                    " deg / " + std::to_string(device_config_.variant.resolution_cdeg) +
                    " cdeg is not an LMS200 variant");
    }
    ModeOfBaud(baud_);  // throws for a rate the unit does not offer
    config_.units = device_config_.variant.millimetres ? kLmsUnitsMm : kLmsUnitsCm;
    config_.availability = device_config_.availability;
}

LmsDevice::~LmsDevice() = default;

bool LmsDevice::Streaming() const {
    return mode_ == kLmsModeContinuous || mode_ == kLmsModeMeanValues ||
           mode_ == kLmsModeSubRange || mode_ == kLmsModeMeanSubRange ||
           mode_ == kLmsModePartialScans;
}

const LmsOutput& LmsDevice::Output() const { return composer_->Output(); }

int LmsDevice::SweepsPerMeasurement() const {
    return Output().mode == LmsOutputMode::kPartialScans && Streaming()
               ? 1
               : 100 / Variant().resolution_cdeg;
}

void LmsDevice::NoteError(std::uint8_t number) {
    if (errors_.size() >= 2 * kLmsMaxErrorEntries)
        errors_.erase(errors_.begin(), errors_.begin() + 2);
    errors_.push_back(kLmsErrorTypeTelegram);
    errors_.push_back(number);
}

LmsVariant LmsDevice::Variant() const {
    return {angle_deg_, resolution_cdeg_, config_.units == kLmsUnitsMm};
}

LmsDeviceOutput LmsDevice::Receive(std::span<const std::uint8_t> host_bytes) {
    LmsDeviceOutput out;
    input_.Feed(host_bytes);
    std::uint64_t crc_failures = input_.Counters().crc_failures;
    const auto nak_crc_failures = [&] {
        for (; crc_failures < input_.Counters().crc_failures; ++crc_failures) {
            out.bytes.push_back(kLmsNak);
            ++counters_.naks;
            NoteError(kLmsErrorBadCrc);
        }
    };
    LmsEvent event;
    while (input_.Next(event)) {
        nak_crc_failures();
        if (event.kind == LmsEventKind::kTelegram) Answer(event.payload, out);
    }
    nak_crc_failures();
    return out;
}

void LmsDevice::Reply(std::span<const std::uint8_t> payload, LmsDeviceOutput& out) {
    out.bytes.push_back(kLmsAck);
    AppendTelegram(kLmsHostAddress | kLmsDeviceAddress, payload, out.bytes);
    ++counters_.requests;
}

ModeReply LmsDevice::ChangeMode(const ModeChange& change, LmsDeviceOutput& out) {
    if (const int baud = BaudOfMode(change.mode); baud > 0) {
        out.baud_after = baud;
        return {kLmsModeOk};
    }
    if (change.mode == kLmsModeInstallation) {
        if (change.password != kLmsPassword) {
            NoteError(kLmsErrorModeRejected);
            return {kLmsModeBadPassword};
        }
        mode_ = change.mode;
        return {kLmsModeOk};
    }
    if (change.mode == kLmsModeOnRequest) {
        mode_ = change.mode;
        return {kLmsModeOk};
    }
    const std::optional<LmsOutput> output = OutputOfModeChange(change);
    // The field modes, min-value and range-and-reflectivity modes are not emulated; a sample
    // count or sub-range the unit does not take is refused the same way (telegram listing:
    // 02 "fault"), and the unit keeps its mode.
    if (!output || !OutputProblem(*output, Variant()).empty()) {
        NoteError(kLmsErrorModeRejected);
        return {kLmsModeFault};
    }
    mode_ = change.mode;
    composer_->Reset(*output);
    return {kLmsModeOk};
}

bool LmsDevice::AcceptsConfig(const LmsConfig& c) const {
    // Availability: bits 0-2 (high, real-time indices, dazzle without effect; sicktoolbox
    // SetSickAvailability refuses anything above 7).
    return mode_ == kLmsModeInstallation && (c.units == kLmsUnitsCm || c.units == kLmsUnitsMm) &&
           FindMeasuringMode(c.measuring_mode) != nullptr && c.availability <= 0x07;
}

void LmsDevice::Answer(std::span<const std::uint8_t> request, LmsDeviceOutput& out) {
    const auto nak = [&] {
        out.bytes.push_back(kLmsNak);
        ++counters_.naks;
    };
    switch (request[0]) {
        case kLmsModeChange: {
            const auto change = DecodeModeChange(request);
            if (!change) return nak();
            LmsDeviceOutput reply;
            const ModeReply result = ChangeMode(change.value, reply);
            Reply(Encode(result), out);
            if (reply.baud_after > 0) out.baud_after = reply.baud_after;
            return;
        }
        case kLmsScanRequest: {
            const auto scan = DecodeScanRequest(request);
            // 30 01 is the only 0x30 request the reference and the drivers know.
            if (!scan || scan.value.kind != 0x01) return nak();
            return Reply(OnRequestTelegram(LmsOutput{}), out);
        }
        case kLmsMeanValuesRequest:
        case kLmsSubRangeRequest:
        case kLmsMeanSubRangeRequest: {
            const std::optional<LmsOutput> output = OutputOfRequest(request);
            if (!output) return nak();
            // A request is refused as a malformed one is: the telegram listing gives these
            // requests no reply code for "fault" (0x20's 02).
            if (!OutputProblem(*output, Variant()).empty()) {
                NoteError(kLmsErrorRequestRejected);
                return nak();
            }
            return Reply(OnRequestTelegram(*output), out);
        }
        case kLmsStatusRequest: {
            if (request.size() != 1) return nak();
            StatusReply status;
            status.operating_mode = mode_;
            status.angle_deg = angle_deg_;
            status.resolution_cdeg = resolution_cdeg_;
            status.measuring_mode = config_.measuring_mode;
            status.units = config_.units;
            return Reply(Encode(status), out);
        }
        case kLmsErrorRequest: {
            if (request.size() != 1) return nak();
            // Reported once: the next request shows only what happened since.
            const ErrorReply errors{std::move(errors_)};
            errors_.clear();
            return Reply(Encode(errors), out);
        }
        case kLmsTypeRequest:
            if (request.size() != 1) return nak();
            return Reply(Encode(TypeReply{device_config_.type}), out);
        case kLmsVariantRequest: {
            const auto variant = DecodeVariantRequest(request);
            if (!variant) return nak();
            const LmsVariant wanted{variant.value.angle_deg, variant.value.resolution_cdeg, true};
            if (wanted.Valid()) {
                angle_deg_ = variant.value.angle_deg;
                resolution_cdeg_ = variant.value.resolution_cdeg;
                history_.clear();
                // A sub-range the new variant does not have ends the stream; a mean restarts.
                if (!OutputProblem(Output(), Variant()).empty()) {
                    mode_ = kLmsModeOnRequest;
                    composer_->Reset({});
                } else {
                    composer_->Reset(Output());
                }
            }
            return Reply(Encode(VariantReply{wanted.Valid(), angle_deg_, resolution_cdeg_}), out);
        }
        case kLmsConfigRead:
            if (request.size() != 1) return nak();
            return Reply(Encode(ConfigReply{config_}), out);
        case kLmsConfigWrite: {
            const auto write = DecodeConfigWrite(request);
            if (!write) return nak();
            const bool accepted = AcceptsConfig(write.value.config);
            if (accepted) {
                config_ = write.value.config;
            } else {
                NoteError(kLmsErrorConfigRejected);
            }
            return Reply(Encode(ConfigWriteReply{accepted, config_}), out);
        }
        default:
            return nak();
    }
}

std::vector<std::uint8_t> LmsDevice::ScanTelegram(const MeasuredScan& scan,
                                                  std::uint8_t real_time_index) const {
    const LmsVariant variant = Variant();
    if (static_cast<int>(scan.values.size()) != variant.BeamCount()) {
        throw Error("LMS emulator: the scan source gave " + std::to_string(scan.values.size()) +
                    " values for a variant of " + std::to_string(variant.BeamCount()) + " beams");
    }
    detail::LmsOutputComposer all_values;
    const auto payload = all_values.Compose(scan, 0, Context(real_time_index));
    return EncodeTelegram(kLmsHostAddress | kLmsDeviceAddress, *payload);
}

detail::ComposeContext LmsDevice::Context(std::uint8_t real_time_index) const {
    detail::ComposeContext context;
    context.variant = Variant();
    context.measuring_mode = FindMeasuringMode(config_.measuring_mode);
    context.flags =
        MakeFlagRule(device_config_.fields, context.variant.MetresPerUnit(), config_.availability);
    if (SendsRealTimeIndex()) context.real_time_index = real_time_index;
    return context;
}

std::optional<std::vector<std::uint8_t>> LmsDevice::StreamTelegram(const MeasuredScan& scan,
                                                                   std::int64_t sweep) {
    if (static_cast<int>(scan.values.size()) != Variant().BeamCount()) {
        throw Error("LMS emulator: the scan source gave " + std::to_string(scan.values.size()) +
                    " values for a variant of " + std::to_string(Variant().BeamCount()) + " beams");
    }
    // The real-time index counts sweeps (one byte, as sicktoolbox reads it).
    const auto payload =
        composer_->Compose(scan, sweep, Context(static_cast<std::uint8_t>(sweep & 0xFF)));
    if (!payload) return std::nullopt;
    return EncodeTelegram(kLmsHostAddress | kLmsDeviceAddress, *payload);
}

void LmsDevice::SetLatestScan(const MeasuredScan& scan, std::uint8_t real_time_index) {
    if (static_cast<int>(scan.values.size()) != Variant().BeamCount()) return;
    if (history_.size() >= static_cast<std::size_t>(kLmsMaxMeanSamples)) history_.pop_front();
    history_.push_back(scan);
    latest_index_ = real_time_index;
}

std::vector<std::uint8_t> LmsDevice::OnRequestTelegram(const LmsOutput& output) const {
    // Scans of another variant (before a 0x3B) are not averaged with this one's.
    const int n = Variant().BeamCount();
    std::vector<const MeasuredScan*> scans;
    for (auto it = history_.rbegin(); it != history_.rend(); ++it) {
        if (static_cast<int>(it->values.size()) != n) break;
        scans.insert(scans.begin(), &*it);
        if (static_cast<int>(scans.size()) >= std::max(1, output.samples)) break;
    }
    const MeasuredScan not_valid{
        0.0, std::vector<std::uint16_t>(static_cast<std::size_t>(n), kScanNotValid)};
    if (scans.empty()) scans.push_back(&not_valid);
    // A mean over fewer scans than asked (the unit has not measured n yet) says so in its
    // samples byte.
    LmsOutput composed = output;
    if (composed.Mean()) composed.samples = static_cast<int>(scans.size());
    detail::LmsOutputComposer composer;
    composer.Reset(composed);
    std::optional<std::vector<std::uint8_t>> payload;
    for (const MeasuredScan* scan : scans)
        payload = composer.Compose(*scan, 0, Context(latest_index_));
    return *payload;
}

}  // namespace sistr::sensor
