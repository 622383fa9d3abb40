# genu_core: pure C++20 + Eigen (no Qt, threads, I/O or logging). Sources are picked up by folder so
# that adding a file to core/<area>/ needs no edit here.
file(GLOB_RECURSE genu_core_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")

# The built-in CF1 description is compiled in, so that genu-cli and the twin need no file at run time.
set(genu_builtin_robot "${PROJECT_SOURCE_DIR}/resources/robots/upv-3ups-rpu-cf1.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${genu_builtin_robot}")
file(READ "${genu_builtin_robot}" GENU_BUILTIN_ROBOT_JSON)
configure_file(model/builtin_robot_description.cpp.in
               "${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_robot_description.cpp" @ONLY)

add_library(genu_core STATIC ${genu_core_sources}
            "${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_robot_description.cpp")
target_include_directories(genu_core PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(genu_core PUBLIC Eigen3::Eigen PRIVATE genu_warnings)
target_compile_features(genu_core PUBLIC cxx_std_20)
