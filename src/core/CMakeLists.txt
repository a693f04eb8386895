# geste_core is the science, with no Qt: each folder is its own static library
# (geste_common, geste_model, ...) so the layering is checked by the linker and a module
# can be built and tested alone. geste_core is the union the doors (CLI, GUI) link.

# geste_add_core_module(NAME DEPENDS geste_x Eigen3::Eigen ...): every .cpp of the folder.
# (A glob with CONFIGURE_DEPENDS, so adding a file to a module needs no CMake edit.)
function(geste_add_core_module name)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  set(target geste_${name})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC "${PROJECT_SOURCE_DIR}/src")
  target_link_libraries(${target} PUBLIC ${ARG_DEPENDS})
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  geste_set_warnings(${target})
  foreach(dep IN LISTS ARG_DEPENDS)
    if(dep MATCHES "^Qt")
      message(FATAL_ERROR "${target}: the core must not link Qt (${dep})")
    endif()
  endforeach()
endfunction()

add_library(geste_core INTERFACE)
foreach(module IN LISTS GESTE_CORE_MODULES)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt")
    add_subdirectory(${module})
    target_link_libraries(geste_core INTERFACE geste_${module})
  endif()
endforeach()
