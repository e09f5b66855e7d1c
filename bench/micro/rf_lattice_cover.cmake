wdt_add_micro_bench(rf_lattice_cover SOURCES ${CMAKE_CURRENT_LIST_DIR}/rf_lattice_cover.cpp DEPS wdt::rf)
