geste_add_core_module(fusion DEPENDS geste_common geste_model geste_attitude geste_analysis Eigen3::Eigen Ceres::ceres)
