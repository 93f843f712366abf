brake_add_test_suite(pipeline_tests pipeline ${VTK_LIBRARIES})
