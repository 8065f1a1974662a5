# The operator's console: an HTTP server on loopback that watches a run and relays Stop. It only
# observes what the run hands it (frames of the gantry loop, state, events), so it links core
# alone; the CLI joins it to experiments' run.
# GLOBAL: the tests link it too, to be a real HTTP client.
pkg_check_modules(cpp-httplib REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)
sistr_add_library(console SOURCES
    src/frame_queue.cpp
    src/console_token.cpp
    src/status_json.cpp
    src/console_server.cpp)
target_link_libraries(sistr_console
    PUBLIC sistr::core Threads::Threads
    PRIVATE PkgConfig::cpp-httplib nlohmann_json::nlohmann_json)
