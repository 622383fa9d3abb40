find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# Shared test support: the allocation guard, numeric helpers, fixtures.
file(GLOB genu_test_support_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp")
add_library(genu_test_support STATIC ${genu_test_support_sources})
target_link_libraries(genu_test_support PUBLIC genu_core GTest::gtest ${CMAKE_DL_LIBS} PRIVATE genu_warnings)
# The allocation counter defines malloc and operator new itself: the compiler must not turn the
# code inside them into calls to the builtins they replace, nor expand the C library call that
# proves the counting (strdup) into a malloc of its own.
set_source_files_properties("${CMAKE_CURRENT_SOURCE_DIR}/support/allocation_functions.cpp"
                            "${CMAKE_CURRENT_SOURCE_DIR}/support/allocation_guard.cpp" PROPERTIES COMPILE_OPTIONS -fno-builtin)
target_compile_definitions(genu_test_support PRIVATE GENU_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Where the lab's reference data lives (../shared/reference beside the clone). Tests that read it are
# registered only when it is there; a newcomer's clone alone still passes.
set(GENU_REFERENCE_DIR "${PROJECT_SOURCE_DIR}/../shared/reference" CACHE PATH
    "The lab's reference data (paper, trajectories/); reference tests are registered when found")
get_filename_component(GENU_REFERENCE_DIR "${GENU_REFERENCE_DIR}" ABSOLUTE)

# genu_add_test_suite(NAME LABEL DIR [REFERENCE]): one executable per layer, all files of DIR.
function(genu_add_test_suite name label dir)
  cmake_parse_arguments(arg "REFERENCE" "" "LIBRARIES" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp")
  if(NOT sources)
    return()
  endif()
  if(arg_REFERENCE AND NOT EXISTS "${GENU_REFERENCE_DIR}/trajectories")
    set(count 0)
    foreach(source IN LISTS sources)
      file(STRINGS "${source}" lines REGEX "^TEST(_F|_P)?\\(")
      list(LENGTH lines n)
      math(EXPR count "${count} + ${n}")
    endforeach()
    message(STATUS "Genu: left out ${count} reference tests of ${name}: "
                   "no reference data at ${GENU_REFERENCE_DIR}/trajectories (set GENU_REFERENCE_DIR)")
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE genu_test_support ${arg_LIBRARIES} GTest::gtest_main genu_warnings)
  target_compile_definitions(${name} PRIVATE
    GENU_REFERENCE_DIR="${GENU_REFERENCE_DIR}"
    GENU_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GENU_CLI_PATH="$<TARGET_FILE:genu-cli>")
  if(arg_REFERENCE)
    # One label: gtest_discover_tests flattens a list-valued LABELS property.
    set(label reference)
    message(STATUS "Genu: reference tests of ${name} registered (data at ${GENU_REFERENCE_DIR})")
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${label}" DISCOVERY_TIMEOUT 120)
endfunction()

genu_add_test_suite(genu_core_tests core core)
genu_add_test_suite(genu_core_reference_tests core core_reference REFERENCE)
genu_add_test_suite(genu_cli_tests cli cli)
if(TARGET genu_cli_tests)
  add_dependencies(genu_cli_tests genu-cli)
endif()
if(TARGET genu_hardware)
  add_subdirectory(hardware)
endif()
if(TARGET genu_database)
  add_subdirectory(database)
endif()
if(TARGET genu_session)
  add_subdirectory(session)
endif()
if(TARGET genu_gui_app)
  add_subdirectory(ui)
endif()
if(TARGET genu_app_common)
  add_subdirectory(package)
endif()

add_test(NAME layering.IncludesRespectLayers
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/check_layering.sh" "${PROJECT_SOURCE_DIR}")
set_tests_properties(layering.IncludesRespectLayers PROPERTIES LABELS layering)

# The house style (.clang-format), with the clang-format it was written for: Debian 12's, 14.
find_program(GENU_CLANG_FORMAT NAMES clang-format-14 clang-format)
set(genu_clang_format_version "")
if(GENU_CLANG_FORMAT)
  execute_process(COMMAND "${GENU_CLANG_FORMAT}" --version OUTPUT_VARIABLE genu_clang_format_version)
endif()
if(genu_clang_format_version MATCHES "version 14\\.")
  add_test(NAME format.FilesAsClangFormatWritesThem
           COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh" "${PROJECT_SOURCE_DIR}" "${GENU_CLANG_FORMAT}")
  set_tests_properties(format.FilesAsClangFormatWritesThem PROPERTIES LABELS format)
else()
  message(STATUS "Genu: left out the format test: it needs clang-format 14 (found: '${GENU_CLANG_FORMAT}')")
endif()

add_subdirectory(bench)
