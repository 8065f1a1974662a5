# Reliability and security (docs/reliability.md): faults injected over real sockets and
# processes, random trajectories, and inputs that try to write outside the output directory.
add_library(sistr_tcp_proxy STATIC tcp_proxy.cpp)
target_include_directories(sistr_tcp_proxy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sistr_tcp_proxy PUBLIC Threads::Threads)
sistr_set_warnings(sistr_tcp_proxy)

sistr_add_test(reliability_sensor_tests SOURCES lms_bit_flip_test.cpp
    LIBS sistr::sensor sistr_tcp_proxy)
sistr_add_test(reliability_rig_tests SOURCES random_trajectories_test.cpp
    LIBS sistr::rig PkgConfig::libmodbus)
sistr_add_test(reliability_cli_tests
    SOURCES link_drop_test.cpp path_escape_test.cpp emulator_bind_test.cpp
        ${PROJECT_SOURCE_DIR}/tests/cli/cli_support.cpp
    LIBS sistr::rig sistr::store PkgConfig::libmodbus sistr_tcp_proxy sistr_test_support
        nlohmann_json::nlohmann_json)
target_include_directories(reliability_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
add_dependencies(reliability_cli_tests sistr)
sistr_add_test(reliability_fuzz_findings_tests SOURCES fuzz_findings_test.cpp
    LIBS sistr::recording sistr::experiments sistr_test_support)
