# Qt Test suites of the workbench (one executable per *_test.cpp), run offscreen. Every test
# function is its own ctest test, App.<suite>.<function>: the list is read from the built
# binary's `-functions` after each build (as gtest_discover_tests does), so a new test
# function needs no CMake edit and none can be forgotten.
if(NOT TARGET geste_app)
  return()
endif()
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)

add_library(geste_app_test_support STATIC test_support.cpp test_support.h)
target_link_libraries(geste_app_test_support PUBLIC geste_app geste_sim Qt6::Test)
target_include_directories(geste_app_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
geste_set_warnings(geste_app_test_support)

file(GLOB suites CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
foreach(source IN LISTS suites)
  get_filename_component(stem "${source}" NAME_WE)
  string(REGEX REPLACE "_test$" "" suite "${stem}")
  set(target geste_app_${stem})
  add_executable(${target} "${source}")
  set_target_properties(${target} PROPERTIES AUTOMOC ON)
  target_link_libraries(${target} PRIVATE geste_app_test_support)
  target_compile_definitions(${target} PRIVATE
    GESTE_TEST_DATA_DIR="${GESTE_TEST_DATA_DIR}"
    GESTE_SOURCE_DATA_DIR="${GESTE_SOURCE_DATA_DIR}")
  geste_set_warnings(${target})

  set(ctest_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_tests.cmake")
  add_custom_command(TARGET ${target} POST_BUILD
    COMMAND "${CMAKE_COMMAND}"
            "-DTEST_EXECUTABLE=$<TARGET_FILE:${target}>"
            "-DTEST_PREFIX=App.${suite}."
            "-DCTEST_FILE=${ctest_file}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/discover_qt_tests.cmake"
    BYPRODUCTS "${ctest_file}"
    VERBATIM)
  set(include_file "${CMAKE_CURRENT_BINARY_DIR}/${target}_include.cmake")
  file(WRITE "${include_file}"
       "if(EXISTS \"${ctest_file}\")\n  include(\"${ctest_file}\")\n"
       "else()\n  add_test(${target}_NOT_BUILT ${target}_NOT_BUILT)\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${include_file}")
endforeach()

# Export tests compare the workbench's files with the CLI's byte for byte: they
# run the geste binary built here, so it is built first and its path compiled in.
if(TARGET geste)
  foreach(suite geste_app_export_csv_test geste_app_workbench_e2e_test geste_app_fusion_mode_test)
    if(TARGET ${suite})
      target_compile_definitions(${suite} PRIVATE GESTE_CLI="$<TARGET_FILE:geste>")
      add_dependencies(${suite} geste)
    endif()
  endforeach()
endif()
