add_executable(sistr
    main.cpp
    signals.cpp
    progress_display.cpp
    run_source.cpp
    run_command.cpp
    console_session.cpp
    console_scan_view.cpp
    check_command.cpp
    rig_emulator_command.cpp
    report_command.cpp
    campaign_report_command.cpp
    calibrate_smoke_command.cpp
    regress_command.cpp
    bench_command.cpp
    console_load_bench.cpp
    lms_emulator_command.cpp
    lms_log_command.cpp
    carmen_command.cpp
    store_commands.cpp
    map_options.cpp
    map_command.cpp
    map_eval_command.cpp
    diagnose_command.cpp
    lz_command.cpp)
target_link_libraries(sistr PRIVATE sistr::recording sistr::experiments sistr::mapping
    sistr::landing sistr::diagnose sistr::reports sistr::rig sistr::sensor sistr::store sistr::console
    CLI11::CLI11
    nlohmann_json::nlohmann_json)
sistr_set_warnings(sistr)
# build/sistr, where the README's commands find it.
set_target_properties(sistr PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
