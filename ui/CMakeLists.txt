# genu_ui: windows, pages, dialogs, live charts and report rendering (Qt Widgets, Charts,
# PrintSupport). It sees core value types and the service interfaces of ui/services/, which the app
# implements over the database and the worker; never the database, hardware or app layers.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Charts PrintSupport Svg)

file(GLOB_RECURSE genu_ui_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
if(NOT genu_ui_sources)
  return()
endif()
add_library(genu_ui STATIC ${genu_ui_sources})
set_target_properties(genu_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_link_libraries(genu_ui PUBLIC genu_core Qt6::Widgets Qt6::Charts Qt6::PrintSupport Qt6::Svg PRIVATE genu_warnings)

# Icons (SVG, crisp at any device pixel ratio) and the style sheet; ui::initialiseResources()
# registers them (Q_INIT_RESOURCE, the library is static).
target_sources(genu_ui PRIVATE "${PROJECT_SOURCE_DIR}/resources/ui/genu_ui.qrc")
# The version the About page, the reports and `genu --version` show.
target_compile_definitions(genu_ui PUBLIC GENU_VERSION="${PROJECT_VERSION}")

# English and Spanish (Qt Linguist). lrelease runs with every build and the .qm files are compiled
# into genu_ui under :/i18n (ui::initialiseResources() registers them); `cmake --build <dir>
# --target genu_ui_lupdate` refreshes the .ts files from the sources of the pages and of the
# composition root (then translate them with Qt Linguist).
find_package(Qt6 6.4 REQUIRED COMPONENTS LinguistTools)
set(genu_ts_files "${PROJECT_SOURCE_DIR}/resources/translations/genu_en.ts" "${PROJECT_SOURCE_DIR}/resources/translations/genu_es.ts")
file(GLOB_RECURSE genu_ui_translated_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.hpp")
qt_add_lupdate(genu_ui TS_FILES ${genu_ts_files}
  SOURCES ${genu_ui_translated_sources} "${PROJECT_SOURCE_DIR}/app/gui/application.cpp" "${PROJECT_SOURCE_DIR}/app/gui/application.hpp"
          "${PROJECT_SOURCE_DIR}/app/gui/live_session_adapter.cpp" "${PROJECT_SOURCE_DIR}/app/gui/live_event_text.cpp"
          "${PROJECT_SOURCE_DIR}/app/session/event_text.cpp"
  INCLUDE_DIRECTORIES "${PROJECT_SOURCE_DIR}"
  OPTIONS -no-obsolete -locations none)
qt_add_lrelease(genu_ui TS_FILES ${genu_ts_files} QM_FILES_OUTPUT_VARIABLE genu_qm_files)
# A resource file of our own (not qt_add_translations' object library), so that the translations
# are inside libgenu_ui.a like the icons.
set(genu_translations_qrc "<!DOCTYPE RCC><RCC version=\"1.0\">\n<qresource prefix=\"/i18n\">\n")
foreach(qm IN LISTS genu_qm_files)
  get_filename_component(qm_name "${qm}" NAME)
  string(APPEND genu_translations_qrc "    <file alias=\"${qm_name}\">${qm}</file>\n")
endforeach()
string(APPEND genu_translations_qrc "</qresource>\n</RCC>\n")
file(CONFIGURE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/genu_translations.qrc" CONTENT "${genu_translations_qrc}")
target_sources(genu_ui PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/genu_translations.qrc")
