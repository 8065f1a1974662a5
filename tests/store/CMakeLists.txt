find_package(SQLite3 REQUIRED)
add_library(sistr_store_test_support STATIC store_test_support.cpp)
target_link_libraries(sistr_store_test_support PUBLIC sistr::recording sistr_test_support)
target_compile_definitions(sistr_store_test_support PRIVATE SISTR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sistr_set_warnings(sistr_store_test_support)

# Records into a store until SIGKILLed (store_kill_test.cpp).
add_executable(store_kill_writer kill_writer_main.cpp)
target_link_libraries(store_kill_writer PRIVATE sistr::store sistr_store_test_support)
sistr_set_warnings(store_kill_writer)

sistr_add_test(store_tests SOURCES store_round_trip_test.cpp store_refusal_test.cpp
    store_import_errors_test.cpp store_kill_test.cpp
    LIBS sistr::store sistr_store_test_support sistr_test_support SQLite::SQLite3
        nlohmann_json::nlohmann_json)
target_compile_definitions(store_tests PRIVATE
    SISTR_STORE_KILL_WRITER="$<TARGET_FILE:store_kill_writer>")
add_dependencies(store_tests store_kill_writer)

# sistr import / export / runs, through the real binary; a read-only store among them.
sistr_add_test(store_cli_tests SOURCES store_cli_test.cpp store_read_only_test.cpp
        ../cli/cli_support.cpp
    LIBS sistr::store sistr_store_test_support sistr_test_support nlohmann_json::nlohmann_json)
target_include_directories(store_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli)
target_compile_definitions(store_cli_tests PRIVATE
    SISTR_STORE_KILL_WRITER="$<TARGET_FILE:store_kill_writer>")
add_dependencies(store_cli_tests sistr store_kill_writer)
