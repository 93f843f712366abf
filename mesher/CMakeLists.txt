brake_add_stage_library(mesher)
target_include_directories(mesher PRIVATE ${GMSH_INCLUDE_DIR})
target_link_libraries(mesher brake_common ${GMSH_LIBRARY} ${VTK_LIBRARIES})
# Nested std::array initialisers ({{...}, {...}}) are idiomatic; GCC's brace warning is noise.
target_compile_options(mesher PRIVATE -Wno-missing-braces)
