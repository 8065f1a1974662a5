# Helpers the integration tests share: child processes with piped output, temporary directories,
# the paths of the project's test data and of ../shared for the conformance tests.
add_library(sistr_test_support STATIC child_process.cpp temp_dir.cpp shared_material.cpp)
target_include_directories(sistr_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sistr_test_support PRIVATE
    SISTR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SISTR_SHARED_DIR="${SISTR_SHARED_DIR}")
sistr_set_warnings(sistr_test_support)
