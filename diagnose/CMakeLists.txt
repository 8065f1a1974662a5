# Diagnosis (spec sections 5 and 6): a recording predicted with the nominal model, where it
# departs located, and the effects that explain it chosen by BIC. Reads recordings only; the
# scene caster and obscurant physics are the sensor's.
#
# The nominal model and every threshold diagnose decides with live in
# experiments/models/nominal.yaml, embedded into the library at configure time (the built-in
# model); `sistr diagnose --model FILE` reads a file of that form over it.
sistr_embed_file(SISTR_NOMINAL_MODEL ${PROJECT_SOURCE_DIR}/experiments/models/nominal.yaml
    src/nominal_model_embedded.hpp.in)
sistr_add_library(diagnose SOURCES
    src/effect.cpp
    src/nominal_model.cpp
    src/scan_geometry.cpp
    src/scan_incidence.cpp
    src/smoke_table.cpp
    src/scan_likelihood.cpp
    src/gantry_model.cpp
    src/continuous_fit.cpp
    src/locate.cpp
    src/diagnose_state.cpp
    src/effect_fits.cpp
    src/effect_fit_support.cpp
    src/range_effect_fits.cpp
    src/geometry_effect_fits.cpp
    src/smoke_effect_fits.cpp
    src/gantry_effect_fits.cpp
    src/explain.cpp
    src/smooth_fit.cpp
    src/correlates.cpp
    src/empirical_fit.cpp
    src/encoder_motion.cpp
    src/edge_displacement.cpp
    src/identifiability.cpp
    src/round_candidates.cpp
    src/residual_figures.cpp
    src/odometry_calibration.cpp
    src/recording_calibration.cpp
    src/self_referenced_diagnosis.cpp
    src/diagnose.cpp
    src/diagnosis_json.cpp
    src/diagnosis_json_reader.cpp)
target_include_directories(sistr_diagnose PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(sistr_diagnose
    PUBLIC sistr::recording
    PRIVATE sistr::core sistr::config sistr::sensor sistr::mapping Ceres::ceres nlohmann_json::nlohmann_json)
