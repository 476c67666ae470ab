# Benchmark programs (run by hand or by the scripts beside them; not part of CTest).
add_executable(bench_timeline bench_timeline.cpp)
target_link_libraries(bench_timeline PRIVATE cocotte_core)
