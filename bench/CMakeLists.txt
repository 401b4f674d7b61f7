find_package(benchmark REQUIRED)
# Each bench/*.cpp is one benchmark program, run on purpose (make bench), never as a test.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE railnoise_lib benchmark::benchmark)
endforeach()
