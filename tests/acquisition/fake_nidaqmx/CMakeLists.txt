# The tests' fake NI-DAQmx: libnidaqmx.so in this build folder (no system directory), loaded by
# nidaqmx_source_test by absolute path. Only the DAQmx functions (and its script controls) are
# exported; the simulator linked into it stays inside.
add_library(fake_nidaqmx SHARED fake_nidaqmx.cpp)
target_link_libraries(fake_nidaqmx PRIVATE geste_sim)
set_target_properties(fake_nidaqmx PROPERTIES
  OUTPUT_NAME nidaqmx
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_options(fake_nidaqmx PRIVATE "LINKER:--exclude-libs,ALL")
geste_set_warnings(fake_nidaqmx)
