# Safe landing zones (seed paper Fig. 3, the field test's Fig. 8): elevation grids, rotor-sized
# plane fits, costs and the chosen site, from a PLY map or a recording (mapped first). OpenCV
# does the raster work (distance transform, box filter).
find_package(OpenCVComponents REQUIRED COMPONENTS core imgproc)
sistr_add_library(landing SOURCES
    src/landing_grid.cpp
    src/landing_plane_fit.cpp
    src/landing_costs.cpp
    src/hazard_clearance.cpp
    src/hazard_search.cpp
    src/huge_page_buffer.cpp
    src/site_margin_choice.cpp
    src/landing_site_selection.cpp
    src/landing_zone.cpp
    src/landing_zone_result.cpp
    src/landing_zone_json.cpp
    src/landing_zone_run.cpp
    src/recording_point_cloud.cpp
    src/scan_projection.cpp
    src/landing_scan_flatness.cpp
    src/landing_pass.cpp)
target_link_libraries(sistr_landing
    PUBLIC Eigen3::Eigen sistr::core sistr::recording
    PRIVATE sistr::mapping nlohmann_json::nlohmann_json
            OpenCV::core OpenCV::imgproc)
