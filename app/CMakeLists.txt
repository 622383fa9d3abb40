# genu-cli: the headless interface of design/cli.md. One file per command under app/cli/.
file(GLOB genu_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(genu-cli ${genu_cli_sources})
target_link_libraries(genu-cli PRIVATE genu_core genu_warnings)
if(TARGET genu_database)
  target_link_libraries(genu-cli PRIVATE genu_database)
endif()
if(TARGET genu_hardware)
  target_link_libraries(genu-cli PRIVATE genu_hardware)
endif()

# genu_app_common: data locations (XDG), the default database, the rotating program log.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/common/CMakeLists.txt")
  add_subdirectory(common)
endif()
