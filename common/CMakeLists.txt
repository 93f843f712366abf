brake_add_stage_library(brake_common)
target_link_libraries(brake_common Eigen3::Eigen nlohmann_json::nlohmann_json)
