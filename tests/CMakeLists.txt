# Every tests/<module>/test_*.cpp is one GoogleTest executable linked against
# hexsweep_<module> (and, transitively, what that module uses). Tests that need
# more name it in HEXSWEEP_TEST_EXTRA_<module>.
find_package(GTest REQUIRED)
include(GoogleTest)

set(HEXSWEEP_TEST_DATA_DIR "${CMAKE_SOURCE_DIR}/tests/data")
# Models fetched by scripts/fetch-data.sh (never committed).
set(HEXSWEEP_FETCHED_DATA_DIR "${CMAKE_SOURCE_DIR}/build-data")

set(HEXSWEEP_TEST_EXTRA_io hexsweep_shapes)
set(HEXSWEEP_TEST_EXTRA_validate hexsweep_shapes hexsweep_io)
set(HEXSWEEP_TEST_EXTRA_repair hexsweep_shapes hexsweep_io hexsweep_validate)
set(HEXSWEEP_TEST_EXTRA_tetra hexsweep_shapes hexsweep_io hexsweep_geometry hexsweep_field)
set(HEXSWEEP_TEST_EXTRA_field hexsweep_shapes hexsweep_tetra hexsweep_io hexsweep_slice)
set(HEXSWEEP_TEST_EXTRA_slice hexsweep_shapes hexsweep_tetra hexsweep_io)
set(HEXSWEEP_TEST_EXTRA_skeleton2d hexsweep_shapes hexsweep_tetra hexsweep_io)
set(HEXSWEEP_TEST_EXTRA_quality hexsweep_shapes hexsweep_io hexsweep_spline hexsweep_optimize)
set(HEXSWEEP_TEST_EXTRA_optimize hexsweep_shapes hexsweep_io)
set(HEXSWEEP_TEST_EXTRA_sweep hexsweep_shapes hexsweep_tetra hexsweep_io hexsweep_pipeline)
set(HEXSWEEP_TEST_EXTRA_spline hexsweep_shapes hexsweep_io)
set(HEXSWEEP_TEST_EXTRA_iga_export hexsweep_shapes hexsweep_io)
set(HEXSWEEP_TEST_EXTRA_pipeline)
set(HEXSWEEP_TEST_EXTRA_report hexsweep_shapes)
set(HEXSWEEP_TEST_EXTRA_geometry hexsweep_shapes)
set(HEXSWEEP_TEST_EXTRA_mesh)
set(HEXSWEEP_TEST_EXTRA_shapes hexsweep_validate)
set(HEXSWEEP_TEST_EXTRA_tools hexsweep_pipeline)
# The batch workflow (workflow/, docs/batch.md): runs snakemake and the hexsweep binary.
set(HEXSWEEP_TEST_EXTRA_workflow hexsweep_shapes hexsweep_io nlohmann_json::nlohmann_json)

file(GLOB _test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(_dir ${_test_dirs})
  if(NOT IS_DIRECTORY ${_dir})
    continue()
  endif()
  get_filename_component(_module ${_dir} NAME)
  if(_module STREQUAL "data")
    continue()
  endif()
  set(_lib hexsweep_${_module})
  if(NOT TARGET ${_lib})
    set(_lib "")
  endif()
  file(GLOB _tests CONFIGURE_DEPENDS ${_dir}/test_*.cpp)
  foreach(_src ${_tests})
    get_filename_component(_name ${_src} NAME_WE)
    set(_target ${_module}_${_name})
    add_executable(${_target} ${_src})
    target_compile_options(${_target} PRIVATE ${HEXSWEEP_WARNINGS})
    target_include_directories(${_target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${_target} PRIVATE
      HEXSWEEP_TEST_DATA_DIR="${HEXSWEEP_TEST_DATA_DIR}"
      HEXSWEEP_FETCHED_DATA_DIR="${HEXSWEEP_FETCHED_DATA_DIR}"
      HEXSWEEP_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      HEXSWEEP_BINARY="$<TARGET_FILE:hexsweep>")
    target_link_libraries(${_target} PRIVATE ${_lib} ${HEXSWEEP_TEST_EXTRA_${_module}} GTest::gtest GTest::gtest_main)
    if(_module STREQUAL "tools" OR _module STREQUAL "workflow")
      add_dependencies(${_target} hexsweep)
    endif()
    gtest_discover_tests(${_target} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  endforeach()
endforeach()

# The scaling benchmark (bench/bench_scaling.sh) at its smallest size: it must
# run and print its table with a row for the run; no timing is asserted.
add_test(NAME bench_scaling_smallest
         COMMAND bash -c "out=$(HEXSWEEP='$<TARGET_FILE:hexsweep>' bash '${CMAKE_SOURCE_DIR}/bench/bench_scaling.sh' --sizes 20k --threads 2) && echo \"$out\" && echo \"$out\" | grep -Eq '^[|] 20k [|] 2 [|] [0-9]+ [|] [0-9.]+ [|]'")
set_tests_properties(bench_scaling_smallest PROPERTIES TIMEOUT 900)
