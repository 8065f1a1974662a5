# The interchange contract (docs/recording-format.md): recording.json, gantry.csv
# (and, with the sensor, scans.csv and scenes). Shared by experiments (writes) and reports (reads).
sistr_add_library(recording SOURCES
    src/sensor_info.cpp
    src/recording_metadata.cpp
    src/line_file.cpp
    src/gantry_csv.cpp
    src/csv_fields.cpp
    src/csv_writer.cpp
    src/ply_points.cpp
    src/json_fields.cpp
    src/scene.cpp
    src/scans_csv.cpp
    src/recording.cpp
    src/recorder_lock.cpp
    src/gz_line_reader.cpp
    src/carmen_log.cpp
    src/carmen_clock.cpp
    src/carmen_import.cpp)
target_link_libraries(sistr_recording PUBLIC sistr::core nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB)
