# Reads recordings and results only (never the rig or sensor code), so it works on another
# lab's data as well as ours.
sistr_add_library(reports SOURCES
    src/tracking_report.cpp
    src/range_statistics.cpp
    src/range_histogram_figure.cpp
    src/gantry_tracking_figure.cpp
    src/range_time_image.cpp
    src/run_conditions.cpp
    src/html_report.cpp
    src/report.cpp
    src/plplot_canvas.cpp
    src/regression.cpp
    src/diagnosis_report.cpp
    src/diagnosis_figures.cpp src/diagnosis_gantry_figure.cpp
    src/diagnosis_empirical_figure.cpp
    src/landing_figures.cpp
    src/landing_zone_page.cpp
    src/section_page.cpp
    src/campaign_statistics.cpp
    src/campaign_figure.cpp
    src/campaign_report.cpp
    src/map_report.cpp)
target_link_libraries(sistr_reports PUBLIC sistr::core sistr::recording sistr::diagnose sistr::landing
    sistr::mapping
    nlohmann_json::nlohmann_json PRIVATE PkgConfig::PLplot)
