# geste_app: the Qt Widgets + Charts workbench as a library (models, controllers, views,
# dialogs), so the Qt Test suites and the benchmark drive exactly the code geste-workbench runs;
# geste-workbench itself is main.cpp only. Qt stays out of geste_core (src/core/CMakeLists.txt).
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Charts Concurrent)

file(GLOB_RECURSE geste_app_sources CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
list(REMOVE_ITEM geste_app_sources "${CMAKE_CURRENT_SOURCE_DIR}/main.cpp")
file(GLOB geste_app_resources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/resources/*.qrc")

add_library(geste_app STATIC ${geste_app_sources} ${geste_app_resources})
set_target_properties(geste_app PROPERTIES AUTOMOC ON AUTORCC ON AUTOUIC ON
                      AUTOUIC_SEARCH_PATHS "${PROJECT_SOURCE_DIR}/ui")
target_include_directories(geste_app PUBLIC "${PROJECT_SOURCE_DIR}/src")
# Only the core modules the window uses today (reading, the session model), so a module in
# progress elsewhere cannot break the workbench's build; the processing panel (issue #6) adds
# geste_pipeline here.
target_link_libraries(geste_app PUBLIC geste_io Qt6::Widgets Qt6::Charts Qt6::Concurrent)
# QStringLiteral/tr everywhere; no implicit const char* -> QString in user-facing text.
target_compile_definitions(geste_app PUBLIC QT_NO_CAST_FROM_BYTEARRAY QT_NO_URL_CAST_FROM_STRING)
geste_set_warnings(geste_app)

add_executable(geste-workbench main.cpp)
set_target_properties(geste-workbench PROPERTIES AUTOMOC ON
                      RUNTIME_OUTPUT_DIRECTORY "${GESTE_TOOL_OUTPUT_DIR}")
target_link_libraries(geste-workbench PRIVATE geste_app)
geste_set_warnings(geste-workbench)
