sistr_add_test(experiments_tests SOURCES experiment_loader_test.cpp planned_run_test.cpp campaign_test.cpp
    experiment_sensor_modes_test.cpp
    LIBS sistr::experiments sistr_test_support)
