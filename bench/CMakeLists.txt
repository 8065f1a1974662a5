# sistr_bench_loop: the gantry loop's Modbus TCP throughput against bare libmodbus, and a
# sustained wall-clock 1 kHz loop (rig/include/sistr/rig/loop_benchmark.hpp).
add_executable(sistr_bench_loop loop_bench_main.cpp)
target_link_libraries(sistr_bench_loop PRIVATE sistr::rig)
sistr_set_warnings(sistr_bench_loop)

# sistr_bench_raycast: simulated LMS200 beams per second on the mock urban scene, single core,
# against the sensor's real-time rate (75 Hz x 361 beams).
add_executable(sistr_bench_raycast raycast_bench.cpp)
target_link_libraries(sistr_bench_raycast PRIVATE sistr::sensor)
target_compile_definitions(sistr_bench_raycast PRIVATE SISTR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sistr_set_warnings(sistr_bench_raycast)

# sistr_bench_lms_decode: LMS200 telegram decoding throughput in MB/s.
add_executable(sistr_bench_lms_decode lms_decode_bench.cpp)
target_link_libraries(sistr_bench_lms_decode PRIVATE sistr::sensor)
sistr_set_warnings(sistr_bench_lms_decode)

# sistr_bench_report: `sistr report` (reports::WriteReport) over a 500-scan characterisation,
# in seconds against the 2 s goal.
add_executable(sistr_bench_report report_bench.cpp)
target_link_libraries(sistr_bench_report PRIVATE sistr::reports sistr::recording)
sistr_set_warnings(sistr_bench_report)

# sistr_bench_store: scans and gantry samples per second written to the native store with the
# 100 ms commit policy, against the LMS200's 75 Hz (goal >= 100x).
add_executable(sistr_bench_store store_bench.cpp)
target_link_libraries(sistr_bench_store PRIVATE sistr::store sistr::rig Threads::Threads)
sistr_set_warnings(sistr_bench_store)

# sistr_bench_mapping RECORDING...: scans aligned per second by `sistr map`'s mapper, single core,
# in both forms of eq. 3: consistent against 750 scans/s, consecutive against 1000, with the time
# per stage.
add_executable(sistr_bench_mapping mapping_bench.cpp)
target_link_libraries(sistr_bench_mapping PRIVATE sistr::mapping benchmark::benchmark)
sistr_set_warnings(sistr_bench_mapping)
# sistr_bench_landing: the full-resolution landing-zone cost map of a 1024 x 1024 grid (2 m rotor
# at 1 cm cells) against the 100 ms goal, and the naive per-window fit's ratio (goal >= 100x).
add_executable(sistr_bench_landing landing_bench.cpp)
target_link_libraries(sistr_bench_landing PRIVATE sistr::landing)
sistr_set_warnings(sistr_bench_landing)
# sistr_bench_diagnose [RECORDING]: diagnose of a 10-minute recording, time per stage, goal < 60 s.
add_executable(sistr_bench_diagnose diagnose_bench.cpp)
target_link_libraries(sistr_bench_diagnose PRIVATE sistr::diagnose)
sistr_set_warnings(sistr_bench_diagnose)

# sistr_bench_load [SECONDS [CLIENTS [POLL_HZ]]]: 8 Modbus clients polling the drive emulator at
# 1 kHz each for 60 s while the controller runs; its loop rate against the unloaded rate.
add_executable(sistr_bench_load load_bench.cpp)
target_link_libraries(sistr_bench_load PRIVATE sistr::rig PkgConfig::libmodbus Threads::Threads)
sistr_set_warnings(sistr_bench_load)
