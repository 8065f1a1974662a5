# The console over real loopback sockets: servers on port 0, started and stopped by each test.
sistr_add_test(console_tests SOURCES frame_queue_test.cpp console_server_test.cpp
    console_page_test.cpp console_live_status_test.cpp console_bind_test.cpp
    LIBS sistr::console PkgConfig::cpp-httplib nlohmann_json::nlohmann_json)

