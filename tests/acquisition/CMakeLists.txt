# The acquisition library (src/acquisition): ring, sources, acquisition thread, recorder, live
# pipeline. The recorder's crash test runs the built `geste record` (GESTE_BINARY) and kills it.
# fake_u6: a LabJack U6 device model under the USB transport (labjack_source_test).
geste_add_test_suite(geste_acquisition_tests DEPENDS geste_acq nlohmann_json::nlohmann_json
                     EXTRA_SOURCES fake_u6.cpp)
target_compile_definitions(geste_acquisition_tests PRIVATE GESTE_BINARY="$<TARGET_FILE:geste>")
add_dependencies(geste_acquisition_tests geste)
# The fake NI-DAQmx library nidaqmx_source_test loads (FAKE_NIDAQMX_PATH, an absolute path).
add_subdirectory(fake_nidaqmx)
add_dependencies(geste_acquisition_tests fake_nidaqmx)
target_compile_definitions(geste_acquisition_tests PRIVATE
  FAKE_NIDAQMX_PATH="$<TARGET_FILE:fake_nidaqmx>")
target_link_libraries(geste_acquisition_tests PRIVATE ${CMAKE_DL_LIBS})
