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
