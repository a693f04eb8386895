geste_add_core_module(earth DEPENDS geste_model ${GeographicLib_LIBRARIES})
target_include_directories(geste_earth SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS})
# The build-tree fallback for finding data/wmm/WMM2025.COF at run time (model_files.h).
target_compile_definitions(geste_earth PRIVATE GESTE_SOURCE_DATA_DIR="${GESTE_SOURCE_DATA_DIR}")
# An installed program finds it at <prefix>/bin/../share/geste/wmm/.
install(FILES "${PROJECT_SOURCE_DIR}/data/wmm/WMM2025.COF" DESTINATION share/geste/wmm)
