# Benchmarks print the figures quoted in README and issue notes; they are never
# run as tests. Each bench/bench_*.cpp is one executable linked to the pipeline.
file(GLOB _benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(_src ${_benches})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_compile_options(${_name} PRIVATE ${HEXSWEEP_WARNINGS})
  target_link_libraries(${_name} PRIVATE hexsweep_pipeline)
endforeach()
