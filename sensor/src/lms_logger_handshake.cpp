// The logger's connection and initialisation handshake (lms_logger.hpp).
#include <chrono>
#include <string>

#include "lms_scan_assembler.hpp"
#include "sistr/sensor/lms_logger.hpp"

namespace sistr::sensor {
namespace {

constexpr int kBaudSearchOrder[] = {9600, 19200, 38400, 500000};  // sicktoolbox Initialize
constexpr int kTries = 2;

std::string Hex(std::uint8_t code) {
    static const char* digits = "0123456789ABCDEF";
    return std::string("0x") + digits[code >> 4] + digits[code & 0xF];
}

}  // namespace

LmsEndpoint LmsEndpoint::Tcp(const std::string& host_port) {
    const auto colon = host_port.rfind(':');
    int port = 0;
    try {
        if (colon != std::string::npos) port = std::stoi(host_port.substr(colon + 1));
    } catch (const std::exception&) {
        port = 0;
    }
    if (colon == std::string::npos || port < 1 || port > 65535) {
        throw Error("LMS endpoint: expected HOST:PORT, got '" + host_port + "'");
    }
    return {"", host_port.substr(0, colon), port};
}

std::string LmsEndpoint::Name() const {
    return device.empty() ? host + ":" + std::to_string(port) : device;
}

LmsLogger::LmsLogger(LmsLoggerConfig config) : config_(std::move(config)) {
    ModeOfBaud(config_.baud);  // throws for a rate the LMS200 does not offer
    if (!config_.variant.Valid()) throw Error("LMS logger: not an LMS200 variant");
    if (const std::string problem = OutputProblem(config_.output, config_.variant);
        !problem.empty()) {
        throw Error("LMS logger: the LMS200 refuses " + problem);
    }
    if (config_.on_request && config_.output.mode == LmsOutputMode::kPartialScans)
        throw Error("LMS logger: partial scans are streamed only (no on-request telegram)");
    if (!config_.clock) {
        const auto start = std::chrono::steady_clock::now();
        config_.clock = [start] {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        };
    }
}

LmsLogger::~LmsLogger() = default;

double LmsLogger::Now() const { return config_.clock(); }

void LmsLogger::Connect() {
    const LmsEndpoint& e = config_.endpoint;
    link_ = e.device.empty() ? OpenTcpLink(e.host, e.port) : OpenSerialLink(e.device, 9600);
}

std::vector<std::uint8_t> LmsLogger::Transact(const std::vector<std::uint8_t>& request,
                                              double timeout_s) {
    const std::uint8_t reply_code = ReplyCode(request[0]);
    const std::vector<std::uint8_t> telegram = EncodeTelegram(kLmsDeviceAddress, request);
    std::vector<std::uint8_t> buffer(1024);
    for (int attempt = 0; attempt < kTries; ++attempt) {
        link_->Write(telegram);
        const double deadline = Now() + timeout_s;
        while (Now() < deadline) {
            const std::size_t n = link_->Read(buffer, 0.05);
            decoder_.Feed(std::span(buffer).first(n));
            LmsEvent event;
            while (decoder_.Next(event)) {
                if (event.kind == LmsEventKind::kNak) {
                    throw LmsError(LmsErrorKind::kNak, link_->Name() +
                                                           ": the unit answered request " +
                                                           Hex(request[0]) + " with NAK");
                }
                if (event.kind == LmsEventKind::kTelegram && event.payload[0] == reply_code) {
                    return event.payload;
                }
            }
        }
    }
    throw LmsError(LmsErrorKind::kTimeout, link_->Name() + ": no reply to request " +
                                               Hex(request[0]) + " within " +
                                               std::to_string(timeout_s) + " s");
}

const LmsHandshake& LmsLogger::Handshake() {
    if (!link_) Connect();
    const std::string& name = link_->Name();
    const auto expect_mode_ok = [&](const std::vector<std::uint8_t>& reply, const char* what) {
        const auto mode = DecodeModeReply(reply);
        if (!mode)
            throw LmsError(LmsErrorKind::kUnexpectedReply,
                           name + ": " + what + ": " + MessageErrorName(mode.error));
        if (mode.value.result != kLmsModeOk) {
            throw LmsError(LmsErrorKind::kRejected, name + ": " + what + " refused (code " +
                                                        std::to_string(mode.value.result) + ")");
        }
    };
    const auto on_request = Encode(ModeChange{kLmsModeOnRequest, "", {}});

    // 1. Find the unit's current rate: it answers the stop-streaming request at that rate.
    bool found = false;
    for (const int baud : kBaudSearchOrder) {
        link_->SetBaud(baud);
        decoder_.Reset();
        try {
            expect_mode_ok(Transact(on_request, config_.mode_timeout_s / 3.0), "values on request");
            handshake_.baud = baud;
            found = true;
            break;
        } catch (const LmsError& e) {
            if (e.Kind() != LmsErrorKind::kTimeout) throw;
        }
    }
    if (!found)
        throw LmsError(LmsErrorKind::kTimeout,
                       name + ": no LMS answers at 9600, 19200, 38400 or 500000 baud");

    // 2. The session baud: the unit replies at the old rate, then switches.
    if (handshake_.baud != config_.baud) {
        expect_mode_ok(
            Transact(Encode(ModeChange{ModeOfBaud(config_.baud), "", {}}), config_.mode_timeout_s),
            "baud change");
        link_->SetBaud(config_.baud);
        decoder_.Reset();
        handshake_.baud = config_.baud;
    }

    // 3. Type string.
    const auto type = DecodeTypeReply(Transact(Encode(TypeRequest{}), config_.reply_timeout_s));
    if (!type || type.value.type.find("LMS2") == std::string::npos) {
        throw LmsError(LmsErrorKind::kUnexpectedReply,
                       name + ": not an LMS2xx (type '" + type.value.type + "')");
    }
    handshake_.type = type.value.type;

    // 4. Variant.
    const LmsVariant& v = config_.variant;
    const auto variant = DecodeVariantReply(
        Transact(Encode(VariantRequest{static_cast<std::uint16_t>(v.fov_deg),
                                       static_cast<std::uint16_t>(v.resolution_cdeg)}),
                 config_.reply_timeout_s));
    if (!variant || !variant.value.accepted) {
        throw LmsError(LmsErrorKind::kRejected, name + ": variant " + std::to_string(v.fov_deg) +
                                                    "/" + std::to_string(v.resolution_cdeg) +
                                                    " refused");
    }

    // 5. Configuration: units, real-time indices and the measuring mode, written in
    //    installation mode if needed.
    const auto read = DecodeConfigReply(Transact(Encode(ConfigRead{}), config_.reply_timeout_s));
    if (!read)
        throw LmsError(LmsErrorKind::kUnexpectedReply,
                       name + ": configuration: " + MessageErrorName(read.error));
    LmsConfig wanted = read.value.config;
    wanted.units = v.millimetres ? kLmsUnitsMm : kLmsUnitsCm;
    if (config_.real_time_indices) wanted.availability |= kLmsAvailabilityRealTimeIndices;
    if (config_.measuring_mode) wanted.measuring_mode = *config_.measuring_mode;
    if (!(wanted == read.value.config)) {
        expect_mode_ok(Transact(Encode(ModeChange{kLmsModeInstallation, kLmsPassword, {}}),
                                config_.mode_timeout_s),
                       "installation mode");
        const auto written =
            DecodeConfigWriteReply(Transact(Encode(ConfigWrite{wanted}), config_.config_timeout_s));
        if (!written || !written.value.accepted) {
            throw LmsError(LmsErrorKind::kRejected, name + ": configuration write refused");
        }
        wanted = written.value.config;
        handshake_.configuration_written = true;
        expect_mode_ok(Transact(on_request, config_.mode_timeout_s), "values on request");
    }
    handshake_.config = wanted;
    handshake_.real_time_indices = (wanted.availability & kLmsAvailabilityRealTimeIndices) != 0;
    handshake_.variant = {variant.value.angle_deg, variant.value.resolution_cdeg,
                          wanted.units == kLmsUnitsMm};

    // 6. Continuous output in the measured-value mode asked for (polling: the unit stays in
    //    values on request, where the handshake left it).
    if (!config_.on_request) {
        expect_mode_ok(
            Transact(Encode(ModeChangeOf(config_.output)), config_.mode_timeout_s),
            (std::string("continuous output (") + OutputModeName(config_.output.mode) + ")")
                .c_str());
    }
    assembler_ = std::make_unique<detail::LmsScanAssembler>(config_.output, handshake_.variant,
                                                            wanted.measuring_mode);
    return handshake_;
}

}  // namespace sistr::sensor
