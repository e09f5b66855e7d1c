wdt_add_micro_bench(mapping_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/mapping_bench.cpp DEPS wdt::mapping wdt::planning)
