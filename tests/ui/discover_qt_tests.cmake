# Writes CTEST_FILE: one add_test per Qt Test function of TEST_EXECUTABLE, named
# TEST_PREFIX<function> and running `TEST_EXECUTABLE <function>` offscreen.
# Called after each build of a suite (tests/ui/CMakeLists.txt).
set(ENV{QT_QPA_PLATFORM} offscreen)
set(ENV{ASAN_OPTIONS} "detect_leaks=0")  # listing functions is not a test run
execute_process(COMMAND "${TEST_EXECUTABLE}" -functions
                OUTPUT_VARIABLE listing ERROR_VARIABLE errors RESULT_VARIABLE status
                TIMEOUT 60)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${TEST_EXECUTABLE} -functions failed (${status}):\n${errors}")
endif()

# LeakSanitizer stays on under GESTE_SANITIZE: the Qt suites run clean without suppressions.
set(environment "QT_QPA_PLATFORM=offscreen")

set(content "")
set(count 0)
string(REPLACE "\n" ";" lines "${listing}")
foreach(line IN LISTS lines)
  string(STRIP "${line}" line)
  if(line MATCHES "^([A-Za-z_][A-Za-z0-9_]*)\\(\\)$")
    set(function "${CMAKE_MATCH_1}")
    set(name "${TEST_PREFIX}${function}")
    string(APPEND content
      "add_test([=[${name}]=] [=[${TEST_EXECUTABLE}]=] [=[${function}]=])\n"
      "set_tests_properties([=[${name}]=] PROPERTIES ENVIRONMENT [=[${environment}]=] TIMEOUT 120)\n")
    math(EXPR count "${count} + 1")
  endif()
endforeach()
if(count EQUAL 0)
  message(FATAL_ERROR "${TEST_EXECUTABLE} lists no test functions:\n${listing}")
endif()
file(WRITE "${CTEST_FILE}" "${content}")
