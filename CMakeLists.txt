cmake_minimum_required(VERSION 3.25)
project(sistr VERSION 0.1.0 LANGUAGES CXX)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SistrTarget)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SISTR_BUILD_TESTS "Build the test suite" ON)
option(SISTR_BUILD_BENCH "Build the benchmarks" ON)
option(SISTR_BUILD_FUZZ "Build the libFuzzer targets (clang; see fuzz/)" OFF)

# Every dependency comes from Debian packages (scripts/setup.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(libmodbus REQUIRED IMPORTED_TARGET libmodbus)
pkg_check_modules(GeographicLib REQUIRED IMPORTED_TARGET geographiclib)
pkg_check_modules(PLplot REQUIRED IMPORTED_TARGET plplot-c++)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Ceres REQUIRED)

# ../shared is the team's contract material: the independent recording checker and recordings
# written by an independent implementation of the spec. Only the conformance tests read it; where
# it is absent they show in ctest as skipped, with the reason. Nothing else needs it.
set(SISTR_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "The team's shared/ folder (optional)")

add_subdirectory(core)
add_subdirectory(config)
add_subdirectory(recording)
add_subdirectory(store)
add_subdirectory(aircraft_model)
add_subdirectory(rig)
add_subdirectory(sensor)
add_subdirectory(mapping)
add_subdirectory(landing)
add_subdirectory(diagnose)
add_subdirectory(experiments)
add_subdirectory(console)
add_subdirectory(reports)
add_subdirectory(cli)

if(SISTR_BUILD_TESTS)
    enable_testing()
    if(NOT EXISTS "${SISTR_SHARED_DIR}/tools/check-recording.py")
        message(STATUS "No ../shared at ${SISTR_SHARED_DIR}: the conformance tests against its "
            "independent checker and recordings will show as skipped (-DSISTR_SHARED_DIR=PATH runs them)")
    endif()
    find_package(GTest REQUIRED)
    include(GoogleTest)
    # Debian's own Python runs the independent checker, the truth generator and the stock Modbus client (pymodbus).
    find_program(SISTR_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
    add_subdirectory(tests)
endif()
if(SISTR_BUILD_BENCH)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
endif()
if(SISTR_BUILD_FUZZ)
    add_subdirectory(fuzz)
endif()
