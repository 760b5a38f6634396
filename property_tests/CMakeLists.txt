# RapidCheck properties of the mesher (executables only: librapidcheck.a is not PIC). ctest runs each property
# with RC_PARAMS="max_success=20 seed=1" (a fixed seed: CI must not be flaky); tools/fuzz-props N runs long campaigns; a failure prints its seed:
# reproduce with RC_PARAMS="seed=<seed>" build/property_tests/test_properties --gtest_filter=<Suite.Name>.
include(GoogleTest)
add_executable(test_properties mesh_properties_test.cpp local_refinement_properties_test.cpp cli_properties_test.cpp scaffold_properties_test.cpp scaffold_mesh_properties_test.cpp
               certificate_properties_test.cpp support/scene_gen.cpp
               ${PROJECT_SOURCE_DIR}/tests/support/test_support.cpp)
target_include_directories(test_properties PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(test_properties PRIVATE hexref_lib rapidcheck rapidcheck_gtest GTest::gtest GTest::gtest_main)
target_compile_definitions(test_properties PRIVATE HEXREF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           HEXREF_BINARY="$<TARGET_FILE:hexref>")
add_dependencies(test_properties hexref)
gtest_discover_tests(test_properties DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS property ENVIRONMENT "RC_PARAMS=max_success=20 seed=1" TIMEOUT 600)
