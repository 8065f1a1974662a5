sistr_add_test(experiments_tests SOURCES experiment_loader_test.cpp planned_run_test.cpp campaign_test.cpp
    LIBS sistr::experiments sistr_test_support)
sistr_add_test(mapping_tests SOURCES mapping_alignment_test.cpp mapping_evaluation_test.cpp
    LIBS sistr::experiments)
