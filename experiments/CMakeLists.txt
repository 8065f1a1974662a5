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
    src/store_recorder.cpp
    src/diagnose/nominal_model.cpp
    src/diagnose/scan_geometry.cpp
    src/diagnose/smoke_table.cpp
    src/diagnose/scan_likelihood.cpp
    src/diagnose/gantry_model.cpp
    src/diagnose/continuous_fit.cpp
    src/diagnose/locate.cpp
    src/diagnose/diagnose_state.cpp
    src/diagnose/effect_fits.cpp
    src/diagnose/effect_fit_support.cpp
    src/diagnose/range_effect_fits.cpp
    src/diagnose/geometry_effect_fits.cpp
    src/diagnose/smoke_effect_fits.cpp
    src/diagnose/gantry_effect_fits.cpp
    src/diagnose/explain.cpp
    src/diagnose/diagnose.cpp
    src/diagnose/diagnosis_json.cpp)
target_link_libraries(sistr_experiments
    PUBLIC sistr::core sistr::recording sistr::rig sistr::sensor sistr::aircraft_model
    PRIVATE sistr::config sistr::store yaml-cpp nlohmann_json::nlohmann_json
    Ceres::ceres)
