sistr_add_test(experiments_tests SOURCES experiment_loader_test.cpp planned_run_test.cpp campaign_test.cpp
    LIBS sistr::experiments sistr_test_support)
sistr_add_test(landing_tests SOURCES landing_plane_fit_test.cpp landing_zone_test.cpp landing_point_cloud_test.cpp
    LIBS sistr::experiments sistr_test_support)
