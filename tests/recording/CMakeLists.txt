sistr_add_test(recording_tests SOURCES recording_metadata_test.cpp gantry_csv_test.cpp
    scans_csv_test.cpp carmen_log_test.cpp carmen_clock_test.cpp csv_writer_test.cpp
    ply_points_test.cpp
    LIBS sistr::recording sistr_test_support)
