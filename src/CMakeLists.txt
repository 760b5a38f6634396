include(GNUInstallDirs)

# One library for the stages (no CGAL headers), one small library for the few translation units that use CGAL
# (named *_cgal.cpp, each behind a plain interface), and the thin CLI.
file(GLOB_RECURSE HEXREF_ALL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER HEXREF_ALL_SOURCES EXCLUDE REGEX "/(cli|api|python)/")
set(HEXREF_CGAL_SOURCES ${HEXREF_ALL_SOURCES})
list(FILTER HEXREF_CGAL_SOURCES INCLUDE REGEX "_cgal\\.cpp$")
set(HEXREF_SOURCES ${HEXREF_ALL_SOURCES})
list(FILTER HEXREF_SOURCES EXCLUDE REGEX "_cgal\\.cpp$")

set(HEXREF_WARNINGS -Wall -Wextra $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)

add_library(hexref_cgal STATIC ${HEXREF_CGAL_SOURCES})
target_include_directories(hexref_cgal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hexref_cgal PRIVATE CGAL::CGAL)
target_compile_options(hexref_cgal PRIVATE ${HEXREF_WARNINGS})

add_library(hexref_lib STATIC ${HEXREF_SOURCES})
target_include_directories(hexref_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${GMPXX_INCLUDE_DIR} ${TETGEN_INCLUDE_DIR})
target_compile_definitions(hexref_lib PUBLIC TETLIBRARY HEXREF_VERSION="${PROJECT_VERSION}")
target_link_libraries(hexref_lib PUBLIC hexref_cgal ${GMPXX_LIBRARY} ${GMP_LIBRARY} TBB::tbb nlohmann_json::nlohmann_json
                      PNG::PNG ZLIB::ZLIB ${TETGEN_LIBRARY})
target_compile_options(hexref_lib PRIVATE ${HEXREF_WARNINGS})
# Position-independent and hidden, so that the same objects link statically into the CLI and the tests and into
# libhexref.so, which exports only the public API (include/hexref/).
set_target_properties(hexref_lib hexref_cgal PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)

# Exodus II output (io/hex_format_exodus.cpp): optional, the rest of hexref does not need it.
if(HEXREF_EXODUS)
  find_path(EXODUS_INCLUDE_DIR exodusII.h)
  find_library(EXODUS_LIBRARY exoIIv2c)
  find_library(NETCDF_LIBRARY netcdf)
endif()
if(HEXREF_EXODUS AND EXODUS_INCLUDE_DIR AND EXODUS_LIBRARY AND NETCDF_LIBRARY)
  # On the one file that uses it: the other sources keep their flags (and their ccache entries).
  set_source_files_properties(io/hex_format_exodus.cpp PROPERTIES COMPILE_DEFINITIONS HEXREF_HAVE_EXODUS)
  if(NOT EXODUS_INCLUDE_DIR IN_LIST CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES)  # -I/usr/include breaks #include_next
    set_source_files_properties(io/hex_format_exodus.cpp PROPERTIES INCLUDE_DIRECTORIES ${EXODUS_INCLUDE_DIR})
  endif()
  target_link_libraries(hexref_lib PRIVATE ${EXODUS_LIBRARY} ${NETCDF_LIBRARY})
  message(STATUS "hexref: Exodus II output with ${EXODUS_LIBRARY}")
else()
  message(STATUS "hexref: Exodus II output off (HEXREF_EXODUS=${HEXREF_EXODUS}; needs libexodusii-dev)")
endif()

# The public API (include/hexref/, spec/library.md): libhexref.so, installed with its CMake package.
configure_file(${PROJECT_SOURCE_DIR}/include/hexref/version.h.in ${PROJECT_BINARY_DIR}/include/hexref/version.h @ONLY)
file(GLOB HEXREF_API_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/api/*.cpp)
add_library(hexref_shared SHARED ${HEXREF_API_SOURCES})
add_library(hexref::hexref ALIAS hexref_shared)
set_target_properties(hexref_shared PROPERTIES OUTPUT_NAME hexref EXPORT_NAME hexref VERSION ${PROJECT_VERSION}
                      SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR} CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_include_directories(hexref_shared PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                           $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hexref_shared PRIVATE hexref_lib)
target_link_options(hexref_shared PRIVATE -Wl,--exclude-libs,ALL)
if(NOT (HEXREF_ASAN OR HEXREF_TSAN OR HEXREF_FUZZ))  # sanitized shared objects leave the runtime's symbols to the executable that loads them
  target_link_options(hexref_shared PRIVATE -Wl,--no-undefined)
endif()
target_compile_options(hexref_shared PRIVATE ${HEXREF_WARNINGS})

# The CLI's commands as a library (tests/cli tests its option parsers directly), and main.
file(GLOB HEXREF_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
list(FILTER HEXREF_CLI_SOURCES EXCLUDE REGEX "/main\\.cpp$")
add_library(hexref_cli STATIC ${HEXREF_CLI_SOURCES})
target_link_libraries(hexref_cli PUBLIC hexref_lib)
target_compile_options(hexref_cli PRIVATE ${HEXREF_WARNINGS})
add_executable(hexref ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
target_link_libraries(hexref PRIVATE hexref_cli)
set_target_properties(hexref PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_options(hexref PRIVATE ${HEXREF_WARNINGS})

include(CMakePackageConfigHelpers)
install(TARGETS hexref RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS hexref_shared EXPORT hexrefTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/hexref DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/include/hexref/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hexref)
set(HEXREF_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hexref)
install(EXPORT hexrefTargets NAMESPACE hexref:: DESTINATION ${HEXREF_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/hexrefConfig.cmake.in ${PROJECT_BINARY_DIR}/hexrefConfig.cmake
                              INSTALL_DESTINATION ${HEXREF_CMAKE_DIR})
# 0.x: a minor release may change the API, so only the same major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hexrefConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hexrefConfig.cmake ${PROJECT_BINARY_DIR}/hexrefConfigVersion.cmake
        DESTINATION ${HEXREF_CMAKE_DIR})
