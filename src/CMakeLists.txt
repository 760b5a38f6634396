# One library for the stages (no CGAL headers), one small library for the few translation units that use CGAL
# (named *_cgal.cpp, each behind a plain interface), and the thin CLI.
file(GLOB_RECURSE HEXREF_ALL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER HEXREF_ALL_SOURCES EXCLUDE REGEX "/cli/")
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

file(GLOB HEXREF_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(hexref ${HEXREF_CLI_SOURCES})
target_link_libraries(hexref PRIVATE hexref_lib)
set_target_properties(hexref PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_options(hexref PRIVATE ${HEXREF_WARNINGS})
