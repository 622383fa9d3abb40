# genu_ui_tests (label ui): every page's main flow with Qt Test, offscreen, on a temporary SQLite
# database and the digital twin, through the same service objects the application uses.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
file(GLOB_RECURSE genu_ui_test_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
if(NOT genu_ui_test_sources)
  return()
endif()
add_executable(genu_ui_tests ${genu_ui_test_sources})
set_target_properties(genu_ui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(genu_ui_tests PRIVATE genu_gui_app genu_test_support Qt6::Test GTest::gtest genu_warnings)
target_compile_definitions(genu_ui_tests PRIVATE GENU_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           GENU_CLI_PATH="$<TARGET_FILE:genu-cli>")
gtest_discover_tests(genu_ui_tests PROPERTIES LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen"
                     DISCOVERY_TIMEOUT 120 DISCOVERY_MODE PRE_TEST)
