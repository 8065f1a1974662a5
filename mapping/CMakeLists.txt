# Terrain mapping (seed paper section 2.1, eqs. 1-5): scans aligned on a recording's encoder
# poses, their evaluation, and the map's outputs. Reads recordings only, so it needs no rig.
# The mapper's elevation image (PNG, 32-bit TIFF).
find_package(OpenCVComponents REQUIRED COMPONENTS core imgproc imgcodecs)
sistr_add_library(mapping SOURCES
    src/map_and_write.cpp
    src/map_json.cpp
    src/mapping_checks.cpp
    src/mapping_config.cpp
    src/initial_guess.cpp
    src/prepared_scans.cpp
    src/mapping_evaluation.cpp
    src/mapping_outputs.cpp
    src/mapping_recording.cpp
    src/mapping_run.cpp
    src/odometry_heading.cpp
    src/link_motion.cpp
    src/pair_search.cpp
    src/point_information.cpp
    src/scan_association.cpp
    src/scan_links.cpp
    src/scan_aligner.cpp
    src/patch_terms.cpp
    src/surface_patches.cpp)
target_link_libraries(sistr_mapping
    PUBLIC sistr::core sistr::recording
    PRIVATE Ceres::ceres OpenCV::core OpenCV::imgcodecs)
