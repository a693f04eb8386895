# One test executable per core module (tests/core/<module>/*_test.cpp), plus the
# acquisition and Qt suites. gtest_discover_tests makes every TEST a ctest test.

# geste_add_test_suite(NAME DEPENDS geste_x ...): every *_test.cpp of the calling folder
# (plus any EXTRA_SOURCES, e.g. shared test helpers).
function(geste_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "DEPENDS;EXTRA_SOURCES" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
  add_executable(${name} ${sources} ${ARG_EXTRA_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest GTest::gtest_main)
  # "test_support/test_support.h": what the core suites share (tests/core/test_support/).
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests/core")
  target_compile_definitions(${name} PRIVATE
    GESTE_TEST_DATA_DIR="${GESTE_TEST_DATA_DIR}"
    GESTE_SOURCE_DATA_DIR="${GESTE_SOURCE_DATA_DIR}")
  geste_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

foreach(module IN LISTS GESTE_CORE_MODULES)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/core/${module}/CMakeLists.txt")
    add_subdirectory(core/${module})
  endif()
endforeach()
foreach(dir cli acquisition ui)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt")
    add_subdirectory(${dir})
  endif()
endforeach()
