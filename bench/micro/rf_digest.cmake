wdt_add_micro_bench(rf_digest SOURCES ${CMAKE_CURRENT_LIST_DIR}/rf_digest.cpp DEPS wdt::rf)
