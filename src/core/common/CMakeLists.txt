configure_file(version.h.in "${PROJECT_BINARY_DIR}/generated/core/common/version.h" @ONLY)
geste_add_core_module(common DEPENDS Eigen3::Eigen)
target_include_directories(geste_common PUBLIC "${PROJECT_BINARY_DIR}/generated")
