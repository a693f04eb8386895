# geste_report: the coach's one-page report (PDF through QPdfWriter, HTML) of a protocol run.
# Qt Gui only (QPainter, QTextDocument, QPdfWriter; no Widgets, no Charts), so the CLI and the
# workbench link it and the core stays free of Qt. French and English through Qt's
# translation system: resources/translations/geste_report_{en,fr}.ts, built in as
# :/i18n/geste_report_<lang>.qm (`ninja geste_report_lupdate` refreshes the .ts files).
if(NOT Qt6Gui_FOUND)
  message(STATUS "Qt6 Gui not found: geste report will say it was built without the renderer")
  return()
endif()
file(GLOB geste_report_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(geste_report STATIC ${geste_report_sources})
target_include_directories(geste_report PUBLIC "${PROJECT_SOURCE_DIR}/src")
target_link_libraries(geste_report PUBLIC geste_protocols Qt6::Gui)
target_compile_definitions(geste_report PUBLIC GESTE_HAVE_REPORT
                           PRIVATE QT_NO_CAST_FROM_BYTEARRAY QT_NO_URL_CAST_FROM_STRING)
qt_add_translations(geste_report
  TS_FILES "${PROJECT_SOURCE_DIR}/resources/translations/geste_report_en.ts"
           "${PROJECT_SOURCE_DIR}/resources/translations/geste_report_fr.ts"
  RESOURCE_PREFIX "/i18n"
  LUPDATE_OPTIONS -no-obsolete -locations relative)
geste_set_warnings(geste_report)
