# geste_app: the Qt Widgets + Charts workbench as a library (the Workbench composition root, its
# models, controllers, views, dialogs and exports), so the Qt Test suites and the benchmark
# drive exactly the code geste-workbench runs; geste-workbench itself is main.cpp only.
# Qt stays out of geste_core (src/core/CMakeLists.txt refuses it).
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Charts Concurrent Svg Multimedia LinguistTools)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)

file(GLOB_RECURSE geste_app_sources CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
list(REMOVE_ITEM geste_app_sources "${CMAKE_CURRENT_SOURCE_DIR}/main.cpp")

add_library(geste_app STATIC ${geste_app_sources})
set_target_properties(geste_app PROPERTIES AUTOMOC ON)
# "ui/..." from the top of the tree, "core/..." from src/.
target_include_directories(geste_app PUBLIC "${PROJECT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/src")
# The pipeline (and through it every core module), the calibration fits, the Eq. 9
# uncertainty; nlohmann-json for the calibration files' extra keys; MATLAB .mat through
# Debian's matio; SVG of the plots (QSvgGenerator), PDF (QPdfWriter, in Qt6::Gui); BROAD
# trials (HDF5) through geste_io_hdf5, the one target that links libhdf5; the live sources,
# the recorder and the live pipeline (geste_acq, no Qt of its own); the coach's protocols,
# their report and the feedback rules; the rules' tones through Qt Multimedia's QAudioSink.
target_link_libraries(geste_app PUBLIC
  geste_acq geste_io geste_io_hdf5 geste_pipeline geste_calibration geste_analysis
  geste_protocols geste_feedback geste_report nlohmann_json::nlohmann_json
  PkgConfig::MATIO Qt6::Widgets Qt6::Charts Qt6::Concurrent Qt6::Svg Qt6::Multimedia)
# French and English, built into the app as :/i18n/geste_<lang>.qm (LanguageController).
# `ninja geste_app_lupdate` refreshes the .ts files from the sources.
qt_add_translations(geste_app
  TS_FILES "${PROJECT_SOURCE_DIR}/resources/translations/geste_en.ts"
           "${PROJECT_SOURCE_DIR}/resources/translations/geste_fr.ts"
  RESOURCE_PREFIX "/i18n"
  LUPDATE_OPTIONS -no-obsolete -locations relative)
# Help > About names fast_float's version, which its headers do not carry.
set_property(SOURCE "${CMAKE_CURRENT_SOURCE_DIR}/dialogs/about_dialog.cpp" APPEND PROPERTY
             COMPILE_DEFINITIONS GESTE_FAST_FLOAT_VERSION="${FastFloat_VERSION}")
# The start page offers the source tree's data/ samples when the binary runs from elsewhere.
target_compile_definitions(geste_app PRIVATE GESTE_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# QStringLiteral/tr everywhere; no implicit const char* -> QString in user-facing text.
target_compile_definitions(geste_app PUBLIC QT_NO_CAST_FROM_BYTEARRAY QT_NO_URL_CAST_FROM_STRING)
geste_set_warnings(geste_app)

add_executable(geste-workbench main.cpp)
set_target_properties(geste-workbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${GESTE_TOOL_OUTPUT_DIR}")
target_link_libraries(geste-workbench PRIVATE geste_app)
geste_set_warnings(geste-workbench)
