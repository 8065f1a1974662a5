sistr_add_library(experiments SOURCES
    src/experiment_loader.cpp
    src/campaign_loader.cpp
    src/rig_section.cpp
    src/sensor_section.cpp
    src/sweep_section.cpp
    src/flight_section.cpp
    src/planned_run.cpp
    src/recording_directory.cpp
    src/run_experiment.cpp
    src/true_pose_history.cpp
    src/simulated_scan_source.cpp
    src/obscurant_factory.cpp
    src/sensor_session.cpp
    src/store_recorder.cpp)
target_link_libraries(sistr_experiments
    PUBLIC sistr::core sistr::recording sistr::rig sistr::sensor sistr::aircraft_model
    PRIVATE sistr::config sistr::store yaml-cpp nlohmann_json::nlohmann_json)
