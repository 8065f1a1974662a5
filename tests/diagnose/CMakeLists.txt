# The independent truth generator for `sistr diagnose` (README.md here). These tests check the
# generator and the checker; the test that runs `sistr diagnose` on the catalogue
# (run_all.py --sistr ...) is registered by the diagnose command's own tests.
add_test(NAME diagnose_truth_checker_self_test
    COMMAND ${SISTR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/self_test.py
            ${CMAKE_CURRENT_BINARY_DIR}/self_test)
add_test(NAME diagnose_truth_recordings_are_valid_and_show_their_effects
    COMMAND ${SISTR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_generated.py
            --out ${CMAKE_CURRENT_BINARY_DIR}/truth
            --checker ${SISTR_SHARED_DIR}/tools/check-recording.py)
add_test(NAME diagnose_truth_ray_caster_agrees_with_outside_recordings
    COMMAND ${SISTR_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cross_check_examples.py
            ${SISTR_SHARED_DIR}/examples/independent)
set_tests_properties(diagnose_truth_recordings_are_valid_and_show_their_effects
    PROPERTIES TIMEOUT 600)
