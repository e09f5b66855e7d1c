wdt_add_micro_bench(sim_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/sim_bench.cpp DEPS wdt::sim)
