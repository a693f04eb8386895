# libFuzzer targets (GESTE_BUILD_FUZZ=ON, the "fuzz" preset): every tests/fuzz/fuzz_*.cpp is one
# program fed random bytes, with AddressSanitizer (and its leak checker) and
# UndefinedBehaviorSanitizer, so a crash, a leak or UB in a reader stops the run with the input
# that caused it. scripts/fuzz.sh builds and runs them; tests/fuzz/README.md says how.

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GESTE_BUILD_FUZZ needs clang for libFuzzer: configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ (the fuzz preset does)")
endif()

set(GESTE_FUZZ_SANITIZERS address,undefined)
set(GESTE_FUZZ_COMMON_FLAGS -fno-omit-frame-pointer -fno-sanitize-recover=undefined)

# The readers' libraries get libFuzzer's coverage instrumentation too (fuzzer-no-link), or the
# fuzzer would only see the few branches of the target file and mutate blindly. Set here, on
# the targets, because the top CMakeLists has no global flags by design. Whatever else links
# them in this build (the geste CLI) then needs the sanitizer runtimes: INTERFACE link options
# bring them (the runtimes also define the coverage callbacks), so the whole preset links.
foreach(lib geste_common geste_model geste_io geste_acq)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE
      -fsanitize=fuzzer-no-link,${GESTE_FUZZ_SANITIZERS} ${GESTE_FUZZ_COMMON_FLAGS})
    target_link_options(${lib} INTERFACE -fsanitize=${GESTE_FUZZ_SANITIZERS})
  endif()
endforeach()

file(GLOB fuzz_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp")
foreach(source IN LISTS fuzz_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  # The device protocols' targets (LabJack stream, serial frames) fuzz the acquisition library.
  if(name MATCHES "^fuzz_(labjack|serial)")
    target_link_libraries(${name} PRIVATE geste_acq)
  else()
    target_link_libraries(${name} PRIVATE geste_io)
  endif()
  target_compile_options(${name} PRIVATE
    -fsanitize=fuzzer,${GESTE_FUZZ_SANITIZERS} ${GESTE_FUZZ_COMMON_FLAGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${GESTE_FUZZ_SANITIZERS})
  geste_set_warnings(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/fuzz")
endforeach()
