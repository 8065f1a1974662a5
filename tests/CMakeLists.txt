add_subdirectory(support)
add_subdirectory(core)
add_subdirectory(recording)
add_subdirectory(aircraft_model)
add_subdirectory(rig)
add_subdirectory(sensor)
add_subdirectory(experiments)
add_subdirectory(mapping)
add_subdirectory(landing)
add_subdirectory(cli)
add_subdirectory(store)
add_subdirectory(console)
add_subdirectory(diagnose)
add_subdirectory(reliability)

# The public logs the tests read are byte-exact copies of their upstream files (PROVENANCE.md).
add_test(NAME test_data_lms_public_checksums COMMAND sha256sum --check --quiet SHA256SUMS
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/data/lms-public)
