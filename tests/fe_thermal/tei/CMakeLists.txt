# tei_tests: the TEI library and its command in-process. Unlike brake_add_test_suite it does not
# depend on the brake-judder executable, so that `cmake --build build --target tei_tests` builds
# the TEI without the FE.
file(GLOB _tei_test_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
add_executable(tei_tests ${_tei_test_src})
deal_ii_setup_target(tei_tests)
target_link_libraries(tei_tests brake_tei GTest::gtest GTest::gtest_main)
target_compile_definitions(tei_tests PRIVATE BRAKE_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp"
                                            BRAKE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tei_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 120)
brake_label_test_suite(tei_tests)
