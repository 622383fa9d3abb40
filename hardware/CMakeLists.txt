# genu_hardware: the RobotIo boundary and its backends, the real-time worker, clocks, lock-free
# channels and loop statistics. Core, spdlog (never on the real-time path) and POSIX; no Qt.
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)

file(GLOB_RECURSE genu_hardware_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(genu_hardware STATIC ${genu_hardware_sources})
target_link_libraries(genu_hardware PUBLIC genu_core spdlog::spdlog Threads::Threads PRIVATE genu_warnings)
