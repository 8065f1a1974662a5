# The SICK LMS200: the telegram protocol (codec, stream decoder), the emulated device and its
# emulator (TCP / pty), the logger (serial / TCP links), the measurement model (ray casting
# against the scene's primitives, the nominal model of spec section 5) and the obscurant physics
# (docs/obscurants.md). Links core and recording only (never rig).
#
# The obscurant model's fitted parameters live in data/obscurant_calibration.json, embedded into
# the library at configure time; `sistr calibrate-smoke --write` regenerates it.
sistr_embed_file(SISTR_OBSCURANT_CALIBRATION ${CMAKE_CURRENT_SOURCE_DIR}/data/obscurant_calibration.json
    src/calibration_embedded.hpp.in)

sistr_add_library(sensor SOURCES
    src/lms_crc.cpp
    src/lms_telegram.cpp
    src/lms_messages.cpp
    src/lms_config_messages.cpp
    src/lms_mode_messages.cpp
    src/lms_measuring_mode.cpp
    src/lms_field_flags.cpp
    src/lms_output_mode.cpp
    src/lms_output_composer.cpp
    src/lms_stream.cpp
    src/lms_device.cpp
    src/lms_emulator.cpp
    src/lms_demo_source.cpp
    src/pty_master.cpp
    src/tcp_listener.cpp
    src/lms_fd_link.cpp
    src/serial_link.cpp
    src/tcp_link.cpp
    src/lms_logger_handshake.cpp
    src/lms_logger.cpp
    src/lms_scan_assembler.cpp
    src/material_table.cpp
    src/scene_caster.cpp
    src/measurement_model.cpp
    src/obscurant_uniform.cpp
    src/plume_candle.cpp
    src/downwash_clearing.cpp
    src/extinction_profile.cpp
    src/smoke_fluctuation.cpp
    src/received_power.cpp
    src/smoke_obscurant.cpp
    src/calibration_file.cpp
    src/calibration_fig6_model.cpp
    src/calibration_fig6.cpp)
target_include_directories(sistr_sensor PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(sistr_sensor
    PUBLIC sistr::core sistr::recording Threads::Threads
    PRIVATE Ceres::ceres nlohmann_json::nlohmann_json)
