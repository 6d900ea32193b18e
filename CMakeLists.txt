cmake_minimum_required(VERSION 3.20)
# C is needed by HDF5's CMake module.
project(hexsweep VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(HEXSWEEP_BUILD_TESTS "Build the GoogleTest suites" ON)
option(HEXSWEEP_BUILD_BENCH "Build the benchmarks in bench/" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CGAL REQUIRED)
# CGAL ships a FindOpenMesh module that shadows OpenMesh's own config file.
find_package(OpenMesh CONFIG REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(TBB REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(pugixml REQUIRED)
find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(TETGEN_LIBRARY tet REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)

# Warnings for our own targets only (third-party headers are SYSTEM).
set(HEXSWEEP_WARNINGS -Wall -Wextra)

# hexsweep_module(NAME <name> [DEPS ...]) builds lib/<name>/*.cpp into a static
# library hexsweep_<name>. One library per stage keeps compile units small and
# lets a broken stage fail alone.
function(hexsweep_module)
  cmake_parse_arguments(M "" "NAME;DIR" "DEPS" ${ARGN})
  if(NOT M_DIR)
    set(M_DIR ${CMAKE_CURRENT_SOURCE_DIR}/lib/${M_NAME})
  endif()
  file(GLOB _src CONFIGURE_DEPENDS ${M_DIR}/*.cpp)
  if(_src)
    add_library(hexsweep_${M_NAME} STATIC ${_src})
    target_include_directories(hexsweep_${M_NAME} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/lib ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(hexsweep_${M_NAME} PRIVATE ${HEXSWEEP_WARNINGS})
    target_link_libraries(hexsweep_${M_NAME} PUBLIC ${M_DEPS})
  else()  # header-only so far
    add_library(hexsweep_${M_NAME} INTERFACE)
    target_include_directories(hexsweep_${M_NAME} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/lib ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(hexsweep_${M_NAME} INTERFACE ${M_DEPS})
  endif()
endfunction()

# The stage graph (DESIGN.md). Each module may use only what it lists.
hexsweep_module(NAME mesh DEPS Eigen3::Eigen TBB::tbb)
hexsweep_module(NAME shapes DEPS hexsweep_mesh)
hexsweep_module(NAME io DEPS hexsweep_mesh OpenMeshCore pugixml::pugixml z)
hexsweep_module(NAME repair DEPS hexsweep_mesh CGAL::CGAL)
hexsweep_module(NAME validate DEPS hexsweep_mesh hexsweep_repair CGAL::CGAL)
hexsweep_module(NAME tetra DEPS hexsweep_mesh hexsweep_repair hexsweep_geometry CGAL::CGAL ${TETGEN_LIBRARY})
# GCC 12 reports -Wmaybe-uninitialized inside boost::detail::edge_desc_impl as
# CGAL Mesh_3 instantiates it (a false positive in third-party templates that
# -isystem does not silence, because the instantiation is in our file).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/lib/tetra/mesh3_tetrahedralize.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
target_compile_definitions(hexsweep_tetra PRIVATE TETLIBRARY)
hexsweep_module(NAME geometry DEPS hexsweep_mesh CGAL::CGAL)
hexsweep_module(NAME field DEPS hexsweep_mesh ${CHOLMOD_LIBRARY} nlohmann_json::nlohmann_json)
get_target_property(_field_type hexsweep_field TYPE)
if(_field_type STREQUAL "INTERFACE_LIBRARY")
  target_include_directories(hexsweep_field SYSTEM INTERFACE ${CHOLMOD_INCLUDE_DIR})
else()
  target_include_directories(hexsweep_field SYSTEM PUBLIC ${CHOLMOD_INCLUDE_DIR})
endif()
hexsweep_module(NAME slice DEPS hexsweep_field)
hexsweep_module(NAME skeleton2d DEPS hexsweep_slice hexsweep_io hexsweep_geometry CGAL::CGAL)
hexsweep_module(NAME quality DEPS hexsweep_mesh)
hexsweep_module(NAME optimize DEPS hexsweep_quality hexsweep_geometry)
hexsweep_module(NAME sweep DEPS hexsweep_skeleton2d hexsweep_optimize hexsweep_geometry hexsweep_validate hexsweep_tetra)
hexsweep_module(NAME spline DEPS hexsweep_quality hexsweep_geometry)
hexsweep_module(NAME iga_export DIR ${CMAKE_CURRENT_SOURCE_DIR}/iga_export
                DEPS hexsweep_spline hexsweep_io hdf5::hdf5_cpp hdf5::hdf5 pugixml::pugixml nlohmann_json::nlohmann_json)
hexsweep_module(NAME report DEPS hexsweep_mesh hexsweep_spline nlohmann_json::nlohmann_json)
include(lib/report/viewer/viewer.cmake)
hexsweep_module(NAME pipeline DEPS hexsweep_report hexsweep_io hexsweep_validate hexsweep_tetra hexsweep_sweep hexsweep_iga_export hexsweep_shapes)
target_compile_definitions(hexsweep_pipeline PRIVATE HEXSWEEP_VERSION_STRING="${PROJECT_VERSION}")

file(GLOB HEXSWEEP_TOOL_SRC CONFIGURE_DEPENDS tools/*.cpp)
add_executable(hexsweep ${HEXSWEEP_TOOL_SRC})
target_compile_options(hexsweep PRIVATE ${HEXSWEEP_WARNINGS})
target_compile_definitions(hexsweep PRIVATE HEXSWEEP_VERSION="${PROJECT_VERSION}")
target_link_libraries(hexsweep PRIVATE hexsweep_pipeline CLI11::CLI11)

if(HEXSWEEP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HEXSWEEP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
