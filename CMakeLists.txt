cmake_minimum_required(VERSION 3.25)
project(Genu VERSION 0.1.0 DESCRIPTION "Knee-rehabilitation robot controller and clinician application" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Warnings are fatal in the presets and CI (CMakePresets.json), not for whoever builds Genu with
# another compiler or flags: a new warning there must not stop a packager's build.
option(GENU_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(GENU_HARDENING "Build with the distribution's hardening flags (cmake/hardening.cmake)" ON)
set(GENU_SANITIZE "" CACHE STRING "Sanitizers to build with: empty, 'address,undefined' or 'thread'")
option(GENU_BUILD_TESTS "Build the tests and genu-bench" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Every first-party target gets the same warnings; third-party headers come in as SYSTEM through
# their imported targets, so -Wconversion only judges our code.
add_library(genu_warnings INTERFACE)
target_compile_options(genu_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       $<$<BOOL:${GENU_WARNINGS_AS_ERRORS}>:-Werror>)
if(GENU_SANITIZE)
  target_compile_options(genu_warnings INTERFACE -fsanitize=${GENU_SANITIZE} -fno-omit-frame-pointer)
  target_link_options(genu_warnings INTERFACE -fsanitize=${GENU_SANITIZE})
elseif(GENU_HARDENING)
  include("${PROJECT_SOURCE_DIR}/cmake/hardening.cmake")
endif()

# The real-time path must not allocate: the tests count every allocation, Eigen's included
# (tests/support/allocation_guard.hpp). Not EIGEN_RUNTIME_NO_MALLOC: NDEBUG compiles its check out,
# and where it survives it aborts instead of counting.

add_subdirectory(core)
# Layers arrive one issue at a time; each has its own CMakeLists.txt.
foreach(layer hardware database ui)
  if(EXISTS "${PROJECT_SOURCE_DIR}/${layer}/CMakeLists.txt")
    add_subdirectory(${layer})
  endif()
endforeach()
add_subdirectory(app)

if(GENU_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
include("${PROJECT_SOURCE_DIR}/packaging/cpack.cmake") # install rules and the .deb (make package)
