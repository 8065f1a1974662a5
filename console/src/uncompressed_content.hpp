#pragma once
// Every answer of the console goes out as it is, never compressed. Debian's cpp-httplib 0.11 is
// built with zlib and brotli, and compresses a text answer set with set_content whenever the
// client accepts it; browsers accept brotli, which httplib runs at quality 11: 3.2 s of a core
// for one run's 568 KB report.html (0.03 s sent as it is), taken on the machine that flies the
// rig while the next run of a campaign flies, to save bytes on loopback or the lab's LAN. An
// answer of known length from a content provider is sent as it is, so the console answers so.
#include <httplib.h>

#include <string>

namespace sistr::console {

void SetUncompressedContent(httplib::Response& res, std::string body,
                            const std::string& content_type);

}  // namespace sistr::console
