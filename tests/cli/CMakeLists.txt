sistr_add_test(cli_tests SOURCES cli_run_test.cpp cli_check_test.cpp stock_modbus_client_test.cpp cli_report_test.cpp
    cli_characterisation_test.cpp cli_regress_test.cpp
    cli_campaign_test.cpp cli_carmen_test.cpp cli_html_report_test.cpp cli_store_run_test.cpp
    cli_disk_full_test.cpp cli_diagnose_test.cpp cli_conformance_test.cpp cli_run_modes_test.cpp
    cli_console_test.cpp cli_console_campaign_test.cpp cli_bench_test.cpp
    cli_support.cpp
    LIBS sistr::recording sistr::store sistr_test_support nlohmann_json::nlohmann_json ZLIB::ZLIB
    PkgConfig::cpp-httplib)
add_dependencies(cli_tests sistr)
sistr_add_test(cli_map_tests SOURCES cli_map_test.cpp cli_support.cpp
    LIBS sistr::mapping sistr::reports sistr_test_support nlohmann_json::nlohmann_json)
add_dependencies(cli_map_tests sistr)
# `sistr map` on the wandering-encoder flights of tests/mapping (issue 21's goals, tuning and
# held-out), and its blindness to cmd_* and the scene.
sistr_add_test(cli_map_wander_tests SOURCES cli_map_wander_test.cpp cli_support.cpp
    LIBS sistr_wander_flight sistr::recording sistr::landing sistr_test_support nlohmann_json::nlohmann_json)
add_dependencies(cli_map_wander_tests sistr)
sistr_add_test(cli_lz_tests SOURCES cli_lz_test.cpp cli_support.cpp
    LIBS sistr::recording sistr_test_support nlohmann_json::nlohmann_json ZLIB::ZLIB)
add_dependencies(cli_lz_tests sistr)
find_package(OpenCVComponents REQUIRED COMPONENTS core imgcodecs)
sistr_add_test(cli_diagnose_report_tests SOURCES cli_diagnose_report_test.cpp cli_support.cpp
    LIBS sistr::reports sistr_test_support nlohmann_json::nlohmann_json ZLIB::ZLIB OpenCV::core OpenCV::imgcodecs)
add_dependencies(cli_diagnose_report_tests sistr)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${PROJECT_SOURCE_DIR}/tests/test_costs.cmake)
