file(GLOB geste_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(geste ${geste_cli_sources})
target_include_directories(geste PRIVATE "${PROJECT_SOURCE_DIR}/src")
# geste record needs the acquisition library (live sources, recorder; no Qt).
target_link_libraries(geste PRIVATE geste_core geste_io_hdf5 geste_acq CLI11::CLI11
                                    nlohmann_json::nlohmann_json)
set_target_properties(geste PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${GESTE_TOOL_OUTPUT_DIR}")
geste_set_warnings(geste)
# The coach's report (PDF, HTML) needs Qt Gui: linked when src/report found it.
if(TARGET geste_report)
  target_link_libraries(geste PRIVATE geste_report)
endif()
