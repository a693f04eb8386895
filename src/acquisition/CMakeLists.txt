# geste_acq: live sources, the acquisition thread and its lock-free rings, the recorder and the
# live pipeline (docs/acquisition.md). It links the core only, no Qt: the serial boards are read
# through POSIX termios, so QtSerialPort (and QtCore with it) is not needed, and the CLI and
# the tests stay free of Qt like the core.
file(GLOB geste_acq_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(geste_acq STATIC ${geste_acq_sources})
target_include_directories(geste_acq PUBLIC "${PROJECT_SOURCE_DIR}/src")
find_package(Threads REQUIRED)
set(geste_acq_deps geste_core nlohmann_json::nlohmann_json Threads::Threads)
target_link_libraries(geste_acq PUBLIC ${geste_acq_deps})
# The LabJack U6 driver talks USB through libusb-1.0 (Debian: libusb-1.0-0-dev). Without it the
# driver's packet layer is still built and tested, and `--source labjack` says what is missing.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(LIBUSB IMPORTED_TARGET libusb-1.0)
endif()
if(LIBUSB_FOUND)
  target_link_libraries(geste_acq PRIVATE PkgConfig::LIBUSB)
  target_compile_definitions(geste_acq PRIVATE GESTE_HAVE_LIBUSB)
endif()
# NI-DAQmx is loaded at run time (dlopen) from the system's library directories only: nothing
# of NI is needed to build.
target_link_libraries(geste_acq PRIVATE ${CMAKE_DL_LIBS})
target_compile_features(geste_acq PUBLIC cxx_std_20)
set_target_properties(geste_acq PROPERTIES POSITION_INDEPENDENT_CODE ON)
geste_set_warnings(geste_acq)
foreach(dep IN LISTS geste_acq_deps)
  if(dep MATCHES "^Qt")
    message(FATAL_ERROR "geste_acq: the acquisition library must not link Qt (${dep})")
  endif()
endforeach()
