# Label package: what an installed Genu does (app/common: where data and logs go, the default
# database, the log) and the .deb itself, built by cpack from this build tree, installed into a
# scratch root and checked, lintian included (tests/package/check_package.sh).
find_package(Qt6 6.4 REQUIRED COMPONENTS Core)

add_executable(genu_app_common_tests data_locations_test.cpp)
target_link_libraries(genu_app_common_tests PRIVATE genu_app_common genu_test_support GTest::gtest_main genu_warnings)
gtest_discover_tests(genu_app_common_tests PROPERTIES LABELS package DISCOVERY_TIMEOUT 120)

if(TARGET genu)
  set(genu_with_gui 1)
else()
  set(genu_with_gui 0)
endif()
add_test(NAME package.DebBuildsInstallsRunsAndPassesLintian
         COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/check_package.sh" "${PROJECT_BINARY_DIR}" "${PROJECT_SOURCE_DIR}" ${genu_with_gui})
set_tests_properties(package.DebBuildsInstallsRunsAndPassesLintian PROPERTIES LABELS package TIMEOUT 300)
