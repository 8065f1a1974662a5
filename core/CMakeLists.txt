sistr_add_library(core SOURCES
    src/axis.cpp
    src/liveness_lock.cpp
    src/number_format.cpp
    src/pose.cpp
    src/statistics.cpp
    src/trajectory.cpp)
target_link_libraries(sistr_core PUBLIC Eigen3::Eigen)
