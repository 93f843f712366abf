brake_add_stage_library(judder)
target_link_libraries(judder brake_common Eigen3::Eigen)
