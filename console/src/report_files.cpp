#include "report_files.hpp"

#include <algorithm>
#include <map>
#include <system_error>

namespace sistr::console {
namespace {

bool SafeSegments(const std::string& relative) {
    if (relative.empty() || relative.find('\\') != std::string::npos ||
        relative.find('\0') != std::string::npos) {
        return false;
    }
    std::size_t begin = 0;
    while (begin <= relative.size()) {
        const std::size_t end = std::min(relative.find('/', begin), relative.size());
        const std::string segment = relative.substr(begin, end - begin);
        if (segment.empty() || segment == "." || segment == "..") return false;
        begin = end + 1;
    }
    return true;
}

// True when `inner` is `outer` or below it, both canonical.
bool IsWithin(const std::filesystem::path& outer, const std::filesystem::path& inner) {
    auto o = outer.begin();
    auto i = inner.begin();
    for (; o != outer.end(); ++o, ++i) {
        if (i == inner.end() || *o != *i) return false;
    }
    return true;
}

}  // namespace

std::optional<std::filesystem::path> FileUnder(const std::filesystem::path& root,
                                               const std::string& relative) {
    if (!SafeSegments(relative)) return std::nullopt;
    std::error_code error;
    const std::filesystem::path real_root = std::filesystem::canonical(root, error);
    if (error) return std::nullopt;
    const std::filesystem::path real_file = std::filesystem::canonical(root / relative, error);
    if (error || !IsWithin(real_root, real_file)) return std::nullopt;
    if (!std::filesystem::is_regular_file(real_file, error)) return std::nullopt;
    return real_file;
}

std::string ReportContentType(const std::filesystem::path& file) {
    static const std::map<std::string, std::string> kTypes = {
        {".html", "text/html; charset=utf-8"},
        {".png", "image/png"},
        {".svg", "image/svg+xml"},
        {".csv", "text/csv; charset=utf-8"},
        {".json", "application/json"},
        {".txt", "text/plain; charset=utf-8"},
        {".css", "text/css; charset=utf-8"},
        {".js", "text/javascript; charset=utf-8"}};
    const auto found = kTypes.find(file.extension().string());
    return found == kTypes.end() ? "application/octet-stream" : found->second;
}

}  // namespace sistr::console
