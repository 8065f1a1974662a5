#include "cli_support.hpp"

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <regex>

#include "sistr/core/error.hpp"
#include "sistr/recording/recording.hpp"

namespace sistr::testing {

CommandResult RunSistr(const std::vector<std::string>& args) {
    std::vector<std::string> argv{SISTR_CLI_PATH};
    argv.insert(argv.end(), args.begin(), args.end());
    return RunCommand(argv);
}

std::string RecordingError(const std::filesystem::path& dir, bool need_scans) {
    try {
        recording::ReadRecording(dir, {.need_scans = need_scans});
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

CommandResult CheckRecording(const std::filesystem::path& dir, bool need_scans) {
    std::vector<std::string> argv{SISTR_PYTHON, SharedPath(kChecker).string(), dir.string()};
    if (need_scans) argv.push_back("--need-scans");
    return RunCommand(argv);
}

std::filesystem::path IndependentExample(const std::string& name) {
    return SharedPath("examples/independent/" + name);
}

CommandResult RecordClearCharacterisation(const std::filesystem::path& out) {
    return RunSistr({"run", ExamplePath("characterisation_clear.yaml").string(), "--out",
                     out.string(), "--no-store"});
}

std::filesystem::path StoredLog(const std::string& name) {
    return std::filesystem::path(SISTR_SOURCE_DIR) / "tests/regression" / name;
}

std::filesystem::path ExamplePath(const std::string& name) {
    return std::filesystem::path(SISTR_SOURCE_DIR) / "experiments/examples" / name;
}

std::string SheetExperimentYaml(double hold_s) {
    return std::string(R"(name: sheet
kind: rig_sweep
scene: )") +
           SISTR_SOURCE_DIR + R"(/experiments/scenes/characterisation_sheet.json
scans: 20
sensor: {mount: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}}
path:
  start: {xyz: [1.5, 2.7, 1.0]}
  hold_s: )" +
           std::to_string(hold_s) + R"(
  waypoints: []
)";
}

std::string RunField(const std::filesystem::path& dir, const std::string& key) {
    std::ifstream in(dir / "recording.json");
    const auto json = nlohmann::json::parse(in);
    const auto& value = json.at("run").at(key);
    return value.is_string() ? value.get<std::string>() : value.dump();
}

std::size_t GantryRows(const std::filesystem::path& dir) {
    std::ifstream in(dir / "gantry.csv");
    std::size_t lines = 0;
    std::string line;
    while (std::getline(in, line)) ++lines;
    return lines == 0 ? 0 : lines - 1;
}

int ClosedPort() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = 0;
    ::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr));
    socklen_t len = sizeof(addr);
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
    ::close(fd);
    return ntohs(addr.sin_port);
}

std::string ReadText(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::pair<int, int> PngSize(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    unsigned char head[24] = {};
    in.read(reinterpret_cast<char*>(head), sizeof(head));
    // The signature, then IHDR's length and type; width and height are bytes 16-23, big-endian.
    if (!in || head[1] != 'P' || head[2] != 'N' || head[3] != 'G') return {0, 0};
    const auto be = [&](int i) {
        return (head[i] << 24) | (head[i + 1] << 16) | (head[i + 2] << 8) | head[i + 3];
    };
    return {be(16), be(20)};
}

std::optional<ConsoleLine> ReadConsoleLine(ChildProcess& run) {
    static const std::regex kLine(
        R"(^console: http://(\d+\.\d+\.\d+\.\d+):(\d+)/\?token=([0-9a-f]{32})$)");
    for (int i = 0; i < 20; ++i) {
        const auto line = run.ReadLine(std::chrono::milliseconds(10000));
        if (!line) return std::nullopt;
        std::smatch match;
        if (std::regex_match(*line, match, kLine))
            return ConsoleLine{std::stoi(match[2].str()), match[3].str(), match[1].str()};
    }
    return std::nullopt;
}

}  // namespace sistr::testing
