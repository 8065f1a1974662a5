sistr_add_test(sensor_tests SOURCES
    ray_primitives_test.cpp
    ray_scene_caster_test.cpp
    measurement_model_geometry_test.cpp
    measurement_model_noise_test.cpp
    measurement_model_independent_test.cpp
    scene_reader_test.cpp
    LIBS sistr::sensor sistr_test_support)

# sensor: the LMS200 codec and emulated device (lms_*_test.cpp).
sistr_add_test(sensor_protocol_tests
    SOURCES lms_crc_test.cpp lms_messages_test.cpp lms_stream_test.cpp lms_device_test.cpp
        lms_modes_test.cpp lms_flags_test.cpp lms_on_request_test.cpp lms_scan_assembler_test.cpp
    LIBS sistr::sensor)
# The partial-scan merge is the logger's private part (sensor/src/lms_scan_assembler.hpp).
target_include_directories(sensor_protocol_tests PRIVATE ${PROJECT_SOURCE_DIR}/sensor/src)

# Emulator and logger: links, in-process over TCP, and in separate processes (pty, TCP).
sistr_add_test(sensor_link_tests
    SOURCES lms_link_test.cpp lms_emulator_test.cpp lms_process_test.cpp
        lms_modes_emulator_test.cpp lms_range_modes_test.cpp
    LIBS sistr::sensor sistr_test_support)

# The emulator in a process of its own, for the tests that talk to it over a pty or TCP.
add_executable(lms_emulator_process lms_emulator_process.cpp)
target_link_libraries(lms_emulator_process PRIVATE sistr::sensor)
sistr_set_warnings(lms_emulator_process)
add_dependencies(sensor_link_tests lms_emulator_process)
target_compile_definitions(sensor_link_tests PRIVATE
    LMS_EMULATOR_PROCESS="$<TARGET_FILE:lms_emulator_process>")

# The sistr lms-emulator and lms-log commands end to end.
sistr_add_test(sensor_cli_tests SOURCES lms_cli_test.cpp LIBS sistr::recording sistr_test_support)
add_dependencies(sensor_cli_tests sistr)

sistr_add_test(sensor_obscurant_tests SOURCES
    obscurant_extinction_test.cpp
    obscurant_received_power_test.cpp
    obscurant_downwash_test.cpp
    smoke_plume_test.cpp
    smoke_characterisation_test.cpp
    calibration_fig6_test.cpp
    library_normal_test.cpp
    LIBS sistr::sensor)
target_include_directories(sensor_obscurant_tests PRIVATE ${PROJECT_SOURCE_DIR}/sensor/src)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${PROJECT_SOURCE_DIR}/tests/test_costs.cmake)
