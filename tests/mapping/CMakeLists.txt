sistr_add_test(mapping_tests SOURCES mapping_alignment_test.cpp mapping_evaluation_test.cpp mapping_cost_test.cpp
    scan_association_test.cpp pair_search_test.cpp odometry_heading_test.cpp map_result_test.cpp
    scan_links_test.cpp surface_patches_test.cpp
    LIBS sistr::mapping sistr_test_support nlohmann_json::nlohmann_json)
# Eq. 3's factored cost, per-point B and association are private to the mapper; their tests read
# the headers.
target_include_directories(mapping_tests PRIVATE ${PROJECT_SOURCE_DIR}/mapping/src)
# Issue 21's proof material: simulated rig flights whose encoders wander slowly, cast from a truth
# that is written beside the recording, never into it (wander_flight.hpp), and the score of raw
# encoders, commanded path and mapped poses against that truth (wander_score.hpp). The CLI tests
# map them (tests/cli/cli_map_wander_test.cpp); sistr_wander_flight makes and scores one by hand.
add_library(sistr_wander_flight STATIC wander_flight.cpp wander_score.cpp)
target_include_directories(sistr_wander_flight PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sistr_wander_flight PUBLIC sistr::sensor sistr::recording sistr::mapping)
sistr_set_warnings(sistr_wander_flight)
add_executable(sistr_wander_flight_tool wander_flight_main.cpp)
target_link_libraries(sistr_wander_flight_tool PRIVATE sistr_wander_flight CLI11::CLI11)
set_target_properties(sistr_wander_flight_tool PROPERTIES OUTPUT_NAME sistr_wander_flight)
sistr_set_warnings(sistr_wander_flight_tool)
sistr_add_test(wander_flight_tests SOURCES wander_flight_test.cpp
    LIBS sistr_wander_flight sistr_test_support)
