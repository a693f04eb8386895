add_subdirectory(core)
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/acquisition/CMakeLists.txt")
  add_subdirectory(acquisition)
endif()
# Qt Gui for the report renderer, found here so its imported targets reach src/report and
# src/cli (Qt's targets are scoped to the directory that finds them).
find_package(Qt6 6.4 QUIET COMPONENTS Gui LinguistTools)
add_subdirectory(report)
add_subdirectory(cli)
