# Benchmark programs (run by hand or by the scripts beside them; not part of CTest).
add_executable(bench_timeline bench_timeline.cpp)
target_link_libraries(bench_timeline PRIVATE cocotte_core)
add_executable(bench_neighbour_rule bench_neighbour_rule.cpp)
target_link_libraries(bench_neighbour_rule PRIVATE cocotte_core)
