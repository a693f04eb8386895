geste_add_core_module(calibration DEPENDS geste_model geste_dsp Ceres::ceres)
# SHA-256 of the source session (source_checksum.h): nettle, through pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)
target_link_libraries(geste_calibration PRIVATE PkgConfig::NETTLE)
