# Golden outputs (S89): each case is meshed by `hexref mesh` and `hexref tet2hex`; the canonical stats and the
# SHA-256 of the .hex output must equal golden/expected/. HEXREF_GOLDEN_ACCEPT=1 (tools/golden-accept) rewrites
# them and reports the tests SKIPPED, so an accepting run can never pass as a check.
include(GoogleTest)
add_executable(golden_test golden_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/test_support.cpp)
target_include_directories(golden_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(golden_test PRIVATE hexref_lib GTest::gtest GTest::gtest_main)
target_compile_definitions(golden_test PRIVATE HEXREF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           HEXREF_BINARY="$<TARGET_FILE:hexref>"
                           HEXREF_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/expected")
add_dependencies(golden_test hexref)
gtest_discover_tests(golden_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS golden TIMEOUT 600)

# Golden `hexref check` cases (issue 18): golden/check_cases/*.vtk, written by make_cases.py; seconds, no meshing.
add_executable(check_golden_test check_golden_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/test_support.cpp)
target_include_directories(check_golden_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(check_golden_test PRIVATE hexref_lib GTest::gtest GTest::gtest_main)
target_compile_definitions(check_golden_test PRIVATE HEXREF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           HEXREF_BINARY="$<TARGET_FILE:hexref>" HEXREF_BUILD_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(check_golden_test hexref)
gtest_discover_tests(check_golden_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS golden)
