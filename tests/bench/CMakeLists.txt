# genu-bench: Google Benchmark. Each figure is reported next to a baseline measured in the same run.
file(GLOB genu_bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(genu-bench ${genu_bench_sources})
target_link_libraries(genu-bench PRIVATE genu_core benchmark::benchmark benchmark::benchmark_main genu_warnings)
if(TARGET genu_hardware)
  target_link_libraries(genu-bench PRIVATE genu_hardware)
endif()
