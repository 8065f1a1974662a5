#pragma once
// The campaign's reports as the console serves them (GET /runs/<name>/report/..., GET
// /campaign/report/...): read-only, and only files inside the one report directory asked for,
// since the console may listen on an address others reach (--console-bind).
#include <filesystem>
#include <optional>
#include <string>

namespace sistr::console {

// The regular file `relative` (a request path's tail, already URL-decoded) names under `root`,
// or none: a segment that is empty, "." or "..", a backslash or NUL, or a file whose real path
// (symbolic links followed) leaves root's real path, is refused rather than resolved.
std::optional<std::filesystem::path> FileUnder(const std::filesystem::path& root,
                                               const std::string& relative);

// The Content-Type of the report files sistr writes, by extension (others: octet-stream).
std::string ReportContentType(const std::filesystem::path& file);

}  // namespace sistr::console
