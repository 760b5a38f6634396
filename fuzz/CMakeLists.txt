# Fuzzing (see fuzz/targets.def): the drivers and the seed generator in every build, the regression replay with
# the tests, and one libFuzzer binary fuzz_<target> per line of targets.def with HEXREF_FUZZ (clang).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/targets.def HEXREF_FUZZ_LINES REGEX "^HEXREF_FUZZ_TARGET\\(")
set(HEXREF_FUZZ_TARGETS)
foreach(line ${HEXREF_FUZZ_LINES})
  string(REGEX REPLACE "^HEXREF_FUZZ_TARGET\\(([a-z0-9_]+),.*" "\\1" name "${line}")
  list(APPEND HEXREF_FUZZ_TARGETS ${name})
endforeach()
set_property(DIRECTORY PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets.def)

add_library(hexref_fuzz_drivers STATIC drivers.cpp seeds.cpp)
target_include_directories(hexref_fuzz_drivers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexref_fuzz_drivers PUBLIC hexref_lib)

add_executable(hexref_fuzz_seeds make_seeds.cpp)
target_link_libraries(hexref_fuzz_seeds PRIVATE hexref_fuzz_drivers)

if(HEXREF_FUZZ)
  foreach(name ${HEXREF_FUZZ_TARGETS})
    add_executable(fuzz_${name} fuzz_main.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE HEXREF_FUZZ_NAME=${name})
    target_link_libraries(fuzz_${name} PRIVATE hexref_fuzz_drivers)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
  add_custom_target(fuzzers DEPENDS hexref_fuzz_seeds)
  foreach(name ${HEXREF_FUZZ_TARGETS})
    add_dependencies(fuzzers fuzz_${name})
  endforeach()
endif()

if(HEXREF_BUILD_TESTS)
  include(GoogleTest)
  add_executable(test_fuzz_regressions regression_test.cpp ${PROJECT_SOURCE_DIR}/tests/support/test_support.cpp)
  target_include_directories(test_fuzz_regressions PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(test_fuzz_regressions PRIVATE hexref_fuzz_drivers GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_fuzz_regressions PRIVATE HEXREF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             HEXREF_BINARY="$<TARGET_FILE:hexref>" HEXREF_BUILD_DIR="${CMAKE_BINARY_DIR}"
                             HEXREF_CTEST="${CMAKE_CTEST_COMMAND}")
  add_dependencies(test_fuzz_regressions hexref)
  gtest_discover_tests(test_fuzz_regressions DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endif()
