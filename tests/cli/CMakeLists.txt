# The `geste` command line tested through the built binary: exit statuses 0/1/2, messages on
# stderr (FILE:LINE:COLUMN for input errors), --json validity, no output left behind on failure,
# for every command. The binary's path comes in as GESTE_BINARY; building the suite builds it.
# geste_calibration for its SHA-256 (a file's bytes against the digest of an earlier build's);
# geste_io reads back what geste record wrote (the readers are the independent check).
geste_add_test_suite(geste_cli_tests DEPENDS geste_io nlohmann_json::nlohmann_json geste_calibration
                     EXTRA_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli_test_support.cpp)
target_include_directories(geste_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(geste_cli_tests PRIVATE GESTE_BINARY="$<TARGET_FILE:geste>")
add_dependencies(geste_cli_tests geste)
# The fake NI-DAQmx (tests/acquisition/fake_nidaqmx): record_devices_cli_test puts it in the
# working directory to show geste never loads it from there.
add_dependencies(geste_cli_tests fake_nidaqmx)
target_compile_definitions(geste_cli_tests PRIVATE FAKE_NIDAQMX_PATH="$<TARGET_FILE:fake_nidaqmx>")
