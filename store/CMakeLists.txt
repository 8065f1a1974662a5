# The native store (SQLite, WAL): runs, conditions, gantry samples, scans, events and the files
# that produced them; import from and export to the interchange directory of the spec.
find_package(SQLite3 REQUIRED)
sistr_add_library(store SOURCES
    src/sqlite_handle.cpp
    src/store_file.cpp
    src/run_store.cpp
    src/run_writer.cpp
    src/interrupted_runs.cpp
    src/interchange.cpp
    src/merge_store.cpp)
target_link_libraries(sistr_store PUBLIC sistr::core sistr::recording
    PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json)
