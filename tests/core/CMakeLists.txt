sistr_add_test(core_tests SOURCES pose_test.cpp trajectory_test.cpp statistics_test.cpp
    number_format_test.cpp LIBS sistr::core)
