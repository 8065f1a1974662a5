#include "console_page.hpp"

#include "console_page_css.hpp"
#include "console_page_html.hpp"
#include "console_page_js.hpp"
#include "uncompressed_content.hpp"

namespace sistr::console {
namespace {

httplib::Server::Handler Serve(const char* text, const char* content_type) {
    return [text, content_type](const httplib::Request&, httplib::Response& res) {
        // The page comes with the binary: a browser must not keep a copy past an upgrade.
        res.set_header("Cache-Control", "no-store");
        SetUncompressedContent(res, text, content_type);
    };
}

}  // namespace

void AddPageRoutes(httplib::Server& server) {
    server.Get("/", Serve(kConsolePageHtml, "text/html; charset=utf-8"));
    server.Get("/console.js", Serve(kConsolePageJs, "text/javascript; charset=utf-8"));
    server.Get("/console.css", Serve(kConsolePageCss, "text/css; charset=utf-8"));
}

}  // namespace sistr::console
