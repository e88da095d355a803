add_executable(bench_drag_laws bench_drag_laws.cpp)
target_link_libraries(bench_drag_laws PRIVATE mlf_options mlf::closures benchmark::benchmark)
