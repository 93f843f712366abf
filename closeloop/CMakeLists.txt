brake_add_stage_library(closeloop)
target_link_libraries(closeloop brake_common judder fe_thermal Eigen3::Eigen nlohmann_json::nlohmann_json)
