# Benchmarks (Google Benchmark and whole-command scripts). Figures go to docs/performance.md;
# nothing here is a test. Each bench_<name>.cpp is its own program.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp")
foreach(source IN LISTS bench_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  target_link_libraries(${name} PRIVATE geste_core benchmark::benchmark)
  geste_set_warnings(${name})
endforeach()
# The fusion bench reads the BROAD trials of tests/data/broad (HDF5).
target_link_libraries(bench_fusion PRIVATE geste_io_hdf5)
target_compile_definitions(bench_fusion PRIVATE GESTE_TEST_DATA_DIR="${GESTE_TEST_DATA_DIR}")
# The acquisition bench runs the live path (sources, rings, recorder, live pipeline).
if(TARGET bench_acquisition)
  target_link_libraries(bench_acquisition PRIVATE geste_acq)
endif()
# The device drivers' bench drives the LabJack source over the tests' fake U6.
if(TARGET bench_devices)
  target_sources(bench_devices PRIVATE "${PROJECT_SOURCE_DIR}/tests/acquisition/fake_u6.cpp")
  target_link_libraries(bench_devices PRIVATE geste_acq)
endif()

# The workbench's benchmark needs Qt: only with GESTE_BUILD_APP (bench/workbench/).
if(TARGET geste_app)
  add_subdirectory(workbench)
endif()
