sistr_add_test(experiments_tests SOURCES experiment_loader_test.cpp planned_run_test.cpp campaign_test.cpp
    LIBS sistr::experiments sistr_test_support)
sistr_add_test(mapping_tests SOURCES mapping_alignment_test.cpp mapping_evaluation_test.cpp mapping_cost_test.cpp
    scan_association_test.cpp pair_search_test.cpp
    LIBS sistr::experiments)
# Eq. 3's factored cost, per-point B and association are private to the mapper; their tests read
# the headers.
target_include_directories(mapping_tests PRIVATE ${PROJECT_SOURCE_DIR}/experiments/src/mapping)
sistr_add_test(landing_tests SOURCES landing_plane_fit_test.cpp landing_zone_test.cpp landing_point_cloud_test.cpp
    landing_hazard_clearance_test.cpp
    LIBS sistr::experiments sistr_test_support)
# The distance transform is private to the landing-zone code; its test reads the private header.
target_include_directories(landing_tests PRIVATE ${PROJECT_SOURCE_DIR}/experiments/src/landing)
