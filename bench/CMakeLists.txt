hoplab_bench(slip_bench slip_bench.cpp)
target_link_libraries(slip_bench PRIVATE hoplab_slip)
hoplab_bench(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE hoplab_sim)
