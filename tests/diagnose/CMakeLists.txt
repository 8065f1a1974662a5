# The independent truth generator for `sistr diagnose` (README.md here): tests of the generator
# and the checker, and `sistr diagnose` on the whole concealed-effect catalogue. Cases listed in
# known_failures.txt are reported but do not fail it; any other failing case does. Two tests are
# conformance tests against ../shared (its recording checker, its independent recordings).
# The nominal model file diagnose reads (built in, and --model), its effect vocabulary and the
# diagnosis file read back, as unit tests.
sistr_add_test(diagnose_tests SOURCES nominal_model_test.cpp effect_test.cpp
    diagnosis_json_round_trip_test.cpp diagnosis_json_errors_test.cpp smooth_fit_test.cpp
    edge_displacement_test.cpp
    LIBS sistr::diagnose sistr::core sistr_test_support nlohmann_json::nlohmann_json)
# diagnose on the public LMS logs without a scene: latency and mount yaw against the odometry,
# concealed and recovered, and each log's halves agreeing (the project's own test data).
sistr_add_test(diagnose_real_log_tests SOURCES self_referenced_diagnosis_test.cpp
    LIBS sistr::diagnose sistr::recording sistr::core sistr_test_support)
add_test(NAME diagnose_truth_checker_self_test
    COMMAND ${SISTR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/self_test.py
            ${CMAKE_CURRENT_BINARY_DIR}/self_test)
add_test(NAME diagnose_truth_recordings_are_valid_and_show_their_effects
    COMMAND ${SISTR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_generated.py
            --out ${CMAKE_CURRENT_BINARY_DIR}/truth)
set_tests_properties(diagnose_truth_recordings_are_valid_and_show_their_effects
    PROPERTIES TIMEOUT 600 FIXTURES_SETUP truth_recordings)
sistr_add_conformance_test(NAME diagnose_truth_recordings_pass_the_independent_checker
    NEEDS tools/check-recording.py
    COMMAND ${SISTR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_generated.py
            --out ${CMAKE_CURRENT_BINARY_DIR}/truth --only-checker
            --checker ${SISTR_SHARED_DIR}/tools/check-recording.py)
set_tests_properties(diagnose_truth_recordings_pass_the_independent_checker
    PROPERTIES FIXTURES_REQUIRED truth_recordings)
sistr_add_conformance_test(NAME diagnose_truth_ray_caster_agrees_with_outside_recordings
    NEEDS examples/independent
    COMMAND ${SISTR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cross_check_examples.py
            ${SISTR_SHARED_DIR}/examples/independent)
add_test(NAME diagnose_concealed_effect_catalogue
    COMMAND ${SISTR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_all.py --sistr $<TARGET_FILE:sistr>
            --work ${CMAKE_CURRENT_BINARY_DIR}/catalogue --jobs 2 --quiet
            --known-failures ${CMAKE_CURRENT_SOURCE_DIR}/known_failures.txt)
set_tests_properties(diagnose_concealed_effect_catalogue PROPERTIES TIMEOUT 1500)
# The held-out set (truthgen/held_out.py: 34 cases from a master seed, never tuned on), scored
# strictly, with its own known failures; and a check that its recordings show what they hide.
add_test(NAME diagnose_held_out_recordings_show_their_effects
    COMMAND ${SISTR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_held_out.py
            --out ${CMAKE_CURRENT_BINARY_DIR}/held_out_check)
set_tests_properties(diagnose_held_out_recordings_show_their_effects PROPERTIES TIMEOUT 600)
add_test(NAME diagnose_held_out_set
    COMMAND ${SISTR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_all.py --sistr $<TARGET_FILE:sistr>
            --set held-out --work ${CMAKE_CURRENT_BINARY_DIR}/held_out --jobs 2 --quiet
            --known-failures ${CMAKE_CURRENT_SOURCE_DIR}/held_out_known_failures.txt)
set_tests_properties(diagnose_held_out_set PROPERTIES TIMEOUT 1500)
