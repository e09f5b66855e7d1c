wdt_add_micro_bench(nn_bench SOURCES nn_bench.cpp DEPS wdt::nn)
