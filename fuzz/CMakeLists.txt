# libFuzzer targets (clang only): `cmake --preset fuzz && cmake --build --preset fuzz`, then
# fuzz/run.sh. ASan + UBSan come from the preset's flags; the coverage libFuzzer steers by
# (-fsanitize=fuzzer-no-link) is added here to the code the targets fuzz, and to nothing else, so
# the sanitizer test build that also builds these targets does not trace the numerical code with
# it. Each target links libFuzzer's main. Seed corpora: fuzz/corpus/<target>/.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SISTR_BUILD_FUZZ needs clang (libFuzzer): use the fuzz preset "
        "(clang++-14, Debian's clang-14 and libclang-rt-14-dev)")
endif()

foreach(library sistr_core sistr_config sistr_recording sistr_rig)
    target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link)
endforeach()
# In the sensor and experiments libraries only the parsers' own sources, and nothing of the
# diagnose, mapping and landing libraries: the rest is the numerical code (ray casting, the
# calibration, diagnose, mapping) whose every comparison the coverage would otherwise trace in the
# sanitizer test run (1.5x slower for nothing fuzzed).
set(sensor_parsers lms_telegram lms_stream lms_messages lms_crc lms_config_messages)
list(TRANSFORM sensor_parsers PREPEND ${PROJECT_SOURCE_DIR}/sensor/src/)
list(TRANSFORM sensor_parsers APPEND .cpp)
set(experiment_parsers experiment_loader campaign_loader rig_section sensor_section sweep_section
    flight_section planned_run obscurant_factory)
list(TRANSFORM experiment_parsers PREPEND ${PROJECT_SOURCE_DIR}/experiments/src/)
list(TRANSFORM experiment_parsers APPEND .cpp)
set_source_files_properties(${sensor_parsers} DIRECTORY ${PROJECT_SOURCE_DIR}/sensor
    PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
set_source_files_properties(${experiment_parsers} DIRECTORY ${PROJECT_SOURCE_DIR}/experiments
    PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)

function(sistr_add_fuzzer name)
    cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE ${ARG_LIBS})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(${name} PRIVATE SISTR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    sistr_set_warnings(${name})
endfunction()

sistr_add_fuzzer(fuzz_lms_telegram LIBS sistr::sensor)
sistr_add_fuzzer(fuzz_lms_stream LIBS sistr::sensor)
sistr_add_fuzzer(fuzz_modbus_server LIBS sistr::rig)
sistr_add_fuzzer(fuzz_experiment_yaml LIBS sistr::experiments)
sistr_add_fuzzer(fuzz_recording_json LIBS sistr::recording)
sistr_add_fuzzer(fuzz_recording_csv LIBS sistr::recording)
sistr_add_fuzzer(fuzz_scene LIBS sistr::recording)
sistr_add_fuzzer(fuzz_carmen LIBS sistr::recording)

# Writes the binary seeds (LMS telegrams and streams) into fuzz/corpus/; plain-text seeds are
# files of the repository. Not a fuzzer: an ordinary program built with the targets.
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE sistr::sensor)
sistr_set_warnings(fuzz_make_seeds)
