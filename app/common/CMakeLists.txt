# genu_app_common: what the GUI and genu-cli share as installed programs: where a user's data and
# logs live (XDG), the database used when none is named (QSettings), the rotating log.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core)
find_package(spdlog REQUIRED)

file(GLOB genu_app_common_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(genu_app_common STATIC ${genu_app_common_sources})
target_include_directories(genu_app_common PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(genu_app_common PUBLIC Qt6::Core spdlog::spdlog PRIVATE genu_warnings)

target_link_libraries(genu-cli PRIVATE genu_app_common)
