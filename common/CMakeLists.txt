brake_add_stage_library(brake_common)
target_link_libraries(brake_common Eigen3::Eigen nlohmann_json::nlohmann_json)
# The checkout's absolute path, for finding the figure scripts of a build tree (script_path.h);
# on this one file only, so that the other objects do not depend on where the checkout is.
set_source_files_properties(src/script_path.cc PROPERTIES
  COMPILE_DEFINITIONS BRAKE_SOURCE_TREE="${PROJECT_SOURCE_DIR}")
if(BRAKE_SANITIZE OR BRAKE_FUZZ)
  # Static libraries built with the sanitizers need their runtimes in every program that links
  # them, a user's program built on the installed package too (add_link_options covers only this
  # project's own targets: the install test's consumer failed to link, '__asan_init' undefined).
  target_link_options(brake_common INTERFACE -fsanitize=address,undefined)
endif()
