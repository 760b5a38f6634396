include(GoogleTest)
# One test executable per source folder (tests/<folder>/*.cpp), so an edit rebuilds one small binary.
file(GLOB HEXREF_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${HEXREF_TEST_DIRS})
  get_filename_component(name ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND NOT name STREQUAL "support")
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(sources)
      add_executable(test_${name} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp)
      target_include_directories(test_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      target_link_libraries(test_${name} PRIVATE hexref_lib GTest::gtest GTest::gtest_main)
      target_compile_definitions(test_${name} PRIVATE HEXREF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                 HEXREF_BINARY="$<TARGET_FILE:hexref>" HEXREF_BUILD_DIR="${CMAKE_BINARY_DIR}"
                                 HEXREF_CTEST="${CMAKE_CTEST_COMMAND}")
      if(name STREQUAL "api")
        target_link_libraries(test_${name} PRIVATE hexref_shared)  # the public API, as a consumer links it
      endif()
      if(name STREQUAL "cli")
        target_link_libraries(test_${name} PRIVATE hexref_cli)  # option_values_test.cpp tests the CLI's parsers
      endif()
      if(name STREQUAL "octree")
        target_link_libraries(test_${name} PRIVATE CGAL::CGAL)  # octree_cgal_test.cpp cross-checks against CGAL
      endif()
      add_dependencies(test_${name} hexref)
      gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
    endif()
  endif()
endforeach()

# The installed package (spec/library.md): `cmake --install` into a scratch prefix, a consumer project built against
# it with find_package(hexref), run. Needs hexref and hexref_shared built (the default target builds them).
add_test(NAME Package.ConsumerFindsTheInstalledLibraryAndRunsTheOracle
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_BINARY_DIR}/package_test -P ${CMAKE_CURRENT_SOURCE_DIR}/package/consumer_test.cmake)
set_tests_properties(Package.ConsumerFindsTheInstalledLibraryAndRunsTheOracle PROPERTIES LABELS package TIMEOUT 600)

# The Python module (spec/library.md), from the build tree, with the system Python (numpy and meshio from Debian).
if(TARGET hexref_python)
  add_test(NAME Python.ModuleChecksMeshesAndBridgesMeshio
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python/test_hexref.py)
  set_tests_properties(Python.ModuleChecksMeshesAndBridgesMeshio PROPERTIES LABELS python SKIP_RETURN_CODE 77 TIMEOUT 600
                       ENVIRONMENT "PYTHONPATH=${HEXREF_PYTHON_DIR};HEXREF_TEST_SCRATCH=${CMAKE_BINARY_DIR}/python_test")
else()
  message(STATUS "hexref: no Python module, so no Python tests")
endif()
