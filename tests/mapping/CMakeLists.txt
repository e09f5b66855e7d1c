wdt_add_test(mapping_occupancy_map_test SOURCES occupancy_map_test.cpp DEPS wdt::mapping LABEL unit)
