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
