# Benchmarks (not tests): tools/bench-certificate runs bench_certificate.
add_executable(bench_certificate certificate_bench.cpp)
target_link_libraries(bench_certificate PRIVATE hexref_lib)
