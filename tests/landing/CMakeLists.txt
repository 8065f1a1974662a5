sistr_add_test(landing_tests SOURCES landing_plane_fit_test.cpp landing_zone_test.cpp landing_point_cloud_test.cpp
    landing_hazard_clearance_test.cpp landing_zone_result_test.cpp landing_site_margin_test.cpp
    landing_grid_test.cpp
    LIBS sistr::landing sistr::core sistr::recording sistr_test_support)
# The distance transform, the hazard search and the site choice are private to the landing-zone
# code; their tests read the private headers.
target_include_directories(landing_tests PRIVATE ${PROJECT_SOURCE_DIR}/landing/src)
