# The composition root: genu-cli (app/cli/), the session runner both front ends share
# (app/session/), and the clinician application genu (app/gui/).

# genu_session: one therapy session on a robot backend, recorded (used by `genu-cli session run` and
# by the GUI's live session).
file(GLOB genu_session_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/session/*.cpp")
if(genu_session_sources)
  add_library(genu_session STATIC ${genu_session_sources})
  target_link_libraries(genu_session PUBLIC genu_core genu_hardware genu_database PRIVATE genu_warnings)
  target_compile_definitions(genu_session PRIVATE GENU_SESSION_VERSION="${PROJECT_VERSION}")
endif()

# genu-cli: the headless interface of design/cli.md. One file per command under app/cli/.
file(GLOB genu_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(genu-cli ${genu_cli_sources})
target_link_libraries(genu-cli PRIVATE genu_core genu_database genu_hardware genu_warnings)
if(TARGET genu_session)
  target_link_libraries(genu-cli PRIVATE genu_session)
endif()

# genu_app_common: data locations (XDG), the default database, the rotating program log.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/common/CMakeLists.txt")
  add_subdirectory(common)
endif()

# genu: the clinician application. genu_gui_app holds the service implementations the GUI gets
# (over the database and the session runner), so that the UI tests drive the same objects.
if(TARGET genu_ui)
  file(GLOB genu_gui_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/gui/*.cpp")
  list(REMOVE_ITEM genu_gui_sources "${CMAKE_CURRENT_SOURCE_DIR}/gui/main.cpp")
  if(genu_gui_sources AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/gui/main.cpp")
    add_library(genu_gui_app STATIC ${genu_gui_sources})
    set_target_properties(genu_gui_app PROPERTIES AUTOMOC ON)
    target_link_libraries(genu_gui_app PUBLIC genu_ui genu_database genu_hardware PRIVATE genu_warnings)
    if(TARGET genu_app_common)
      target_link_libraries(genu_gui_app PUBLIC genu_app_common)
    endif()
    if(TARGET genu_session)
      target_link_libraries(genu_gui_app PUBLIC genu_session)
    endif()
    add_executable(genu "${CMAKE_CURRENT_SOURCE_DIR}/gui/main.cpp")
    target_link_libraries(genu PRIVATE genu_gui_app genu_warnings)
  endif()
endif()

# `genu-cli session export --format pdf` renders the GUI's session report (ui/reports through the
# session history adapter of app/gui); a build without the GUI exports csv and json only.
if(TARGET genu_gui_app)
  target_link_libraries(genu-cli PRIVATE genu_gui_app)
  target_compile_definitions(genu-cli PRIVATE GENU_CLI_HAS_REPORTS)
endif()
