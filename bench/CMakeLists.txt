find_package(benchmark REQUIRED)
add_executable(dustsim_bench bench_engine.cpp)
target_link_libraries(dustsim_bench PRIVATE dustsim_core benchmark::benchmark dustsim_warnings)
