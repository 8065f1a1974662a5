// GET /, /console.js and /console.css: the project's own page, served from the binary exactly as
// committed in console/web/, and nothing on it fetched from anywhere else.
// clang-format off
// First: httplib.h includes <resolv.h>, whose macro `_res` breaks Eigen's headers (pose.hpp).
#include "sistr/console/console_server.hpp"
// clang-format on

#include <gtest/gtest.h>
#include <httplib.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace sistr::console {
namespace {

std::string CommittedWebFile(const std::string& name) {
    std::ifstream in(std::string(SISTR_SOURCE_DIR) + "/console/web/" + name, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

TEST(ConsolePage, ThePageItsScriptAndItsStylesAreTheCommittedFilesServedByTheBinary) {
    ConsoleServer server(ConsoleConfig{});
    server.Start();
    httplib::Client client("127.0.0.1", server.Port());
    const struct {
        const char* path;
        const char* file;
        const char* type;
    } kFiles[] = {{"/", "console.html", "text/html"},
                  {"/console.js", "console.js", "text/javascript"},
                  {"/console.css", "console.css", "text/css"}};
    for (const auto& f : kFiles) {
        const auto res = client.Get(f.path);
        ASSERT_TRUE(res) << f.path;
        EXPECT_EQ(res->status, 200) << f.path;
        EXPECT_EQ(res->get_header_value("Content-Type").rfind(f.type, 0), 0u)
            << f.path << ": " << res->get_header_value("Content-Type");
        const std::string committed = CommittedWebFile(f.file);
        ASSERT_FALSE(committed.empty()) << f.file;
        EXPECT_EQ(res->body, committed) << f.path << " differs from console/web/" << f.file;
    }
}

TEST(ConsolePage, ThePageLoadsNothingButTheConsolesOwnFiles) {
    // Every src= and href= in the page is a path on this server, never another host.
    const std::string html = CommittedWebFile("console.html");
    static const std::regex kReference(R"re((?:src|href)="([^"]*)")re");
    int references = 0;
    for (std::sregex_iterator it(html.begin(), html.end(), kReference), end; it != end; ++it) {
        const std::string target = (*it)[1].str();
        EXPECT_TRUE(target == "/console.js" || target == "/console.css") << target;
        ++references;
    }
    EXPECT_EQ(references, 2);
    // The script posts the controls with the token from the page's own address.
    const std::string js = CommittedWebFile("console.js");
    EXPECT_NE(js.find("new URLSearchParams(location.search).get('token')"), std::string::npos);
    EXPECT_NE(js.find("'X-Sistr-Token': token"), std::string::npos);
    EXPECT_EQ(js.find("http"), std::string::npos) << "the script names a host";
}

}  // namespace
}  // namespace sistr::console
