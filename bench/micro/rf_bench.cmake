wdt_add_micro_bench(rf_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/rf_bench.cpp DEPS wdt::rf embree)
