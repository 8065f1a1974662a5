#pragma once
// GET / (console.html), /console.js and /console.css: the page, its script and its styles, the
// project's own files (console/web/) compiled into the library; nothing is fetched elsewhere.
#include <httplib.h>

namespace sistr::console {

void AddPageRoutes(httplib::Server& server);

}  // namespace sistr::console
