# One place for the project's compile options, so every target is built alike.
function(sistr_set_warnings target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wconversion -Wno-sign-conversion)
    target_compile_features(${target} PUBLIC cxx_std_20)
endfunction()

# sistr_add_library(NAME folder SOURCES a.cpp b.cpp) -> target sistr_<folder>, alias sistr::<folder>,
# public headers under <folder>/include.
function(sistr_add_library name)
    cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
    add_library(sistr_${name} ${ARG_SOURCES})
    add_library(sistr::${name} ALIAS sistr_${name})
    target_include_directories(sistr_${name}
        PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    sistr_set_warnings(sistr_${name})
endfunction()

# sistr_add_test(NAME SOURCES a.cpp LIBS sistr::rig ...): one GoogleTest executable, its tests
# registered with ctest one by one.
function(sistr_add_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
    target_compile_definitions(${name} PRIVATE
        SISTR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        SISTR_PYTHON="${SISTR_PYTHON}")
    if(TARGET sistr)
        target_compile_definitions(${name} PRIVATE SISTR_CLI_PATH="$<TARGET_FILE:sistr>")
    endif()
    sistr_set_warnings(${name})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# sistr_add_conformance_test(NAME name NEEDS relative/path COMMAND ...): a test against the team's
# ../shared material (SISTR_SHARED_DIR). Where SISTR_SHARED_DIR/relative/path is absent it is
# still registered, and shows in ctest as skipped, saying why.
function(sistr_add_conformance_test)
    cmake_parse_arguments(ARG "" "NAME;NEEDS" "COMMAND" ${ARGN})
    if(EXISTS "${SISTR_SHARED_DIR}/${ARG_NEEDS}")
        add_test(NAME ${ARG_NAME} COMMAND ${ARG_COMMAND})
    else()
        add_test(NAME ${ARG_NAME} COMMAND ${SISTR_PYTHON} -c
            "print('conformance test against ../shared/${ARG_NEEDS}: not found at ${SISTR_SHARED_DIR}/${ARG_NEEDS}; configure with -DSISTR_SHARED_DIR=PATH to run it'); raise SystemExit(77)")
        set_tests_properties(${ARG_NAME} PROPERTIES SKIP_RETURN_CODE 77)
    endif()
endfunction()

# sistr_embed_file(PREFIX FILE TEMPLATE): a committed data file compiled into a library.
# TEMPLATE (src/NAME.hpp.in) becomes generated/NAME.hpp in the binary directory, with
# @PREFIX_FILE@ the file's path and @PREFIX_TEXT@ its contents; editing the file reconfigures.
function(sistr_embed_file prefix file template)
    set(${prefix}_FILE ${file})
    file(READ ${file} ${prefix}_TEXT)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
    get_filename_component(name ${template} NAME_WLE)
    configure_file(${template} ${CMAKE_CURRENT_BINARY_DIR}/generated/${name} @ONLY)
endfunction()
