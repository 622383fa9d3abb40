# genu_hardware: the RobotIo boundary and its backends, the real-time worker, clocks, lock-free
# channels and loop statistics. Core, spdlog (never on the real-time path) and POSIX; no Qt.
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)

file(GLOB_RECURSE genu_hardware_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(genu_hardware STATIC ${genu_hardware_sources})
target_link_libraries(genu_hardware PUBLIC genu_core spdlog::spdlog Threads::Threads PRIVATE genu_warnings)

# The DAQ backend (hardware/daq/) talks to the cards through comedilib (Debian: libcomedi-dev).
find_path(COMEDI_INCLUDE_DIR comedilib.h REQUIRED)
find_library(COMEDI_LIBRARY comedi REQUIRED)
target_include_directories(genu_hardware SYSTEM PRIVATE ${COMEDI_INCLUDE_DIR})
target_link_libraries(genu_hardware PRIVATE ${COMEDI_LIBRARY})
