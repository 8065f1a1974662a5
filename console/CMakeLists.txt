# The operator's console: an HTTP server on loopback that watches a run and relays Stop and
# E-stop. It only observes what the run hands it (frames of the gantry loop, scans, state,
# events), so it links core alone; the CLI joins it to experiments' run.
#
# The page (web/console.html, .js, .css) is the project's own, compiled in at configure time.
# GLOBAL: the tests link it too, to be a real HTTP client.
pkg_check_modules(cpp-httplib REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
sistr_embed_file(SISTR_CONSOLE_HTML ${CMAKE_CURRENT_SOURCE_DIR}/web/console.html
    src/console_page_html.hpp.in)
sistr_embed_file(SISTR_CONSOLE_JS ${CMAKE_CURRENT_SOURCE_DIR}/web/console.js
    src/console_page_js.hpp.in)
sistr_embed_file(SISTR_CONSOLE_CSS ${CMAKE_CURRENT_SOURCE_DIR}/web/console.css
    src/console_page_css.hpp.in)
sistr_add_library(console SOURCES
    src/console_token.cpp
    src/status_json.cpp
    src/console_page.cpp
    src/report_files.cpp
    src/uncompressed_content.cpp
    src/console_server.cpp)
target_include_directories(sistr_console PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(sistr_console
    PUBLIC sistr::core Threads::Threads
    PRIVATE PkgConfig::cpp-httplib nlohmann_json::nlohmann_json)
