sistr_add_test(mapping_tests SOURCES mapping_alignment_test.cpp mapping_evaluation_test.cpp mapping_cost_test.cpp
    scan_association_test.cpp pair_search_test.cpp odometry_heading_test.cpp map_result_test.cpp
    LIBS sistr::mapping sistr_test_support)
# Eq. 3's factored cost, per-point B and association are private to the mapper; their tests read
# the headers.
target_include_directories(mapping_tests PRIVATE ${PROJECT_SOURCE_DIR}/mapping/src)
