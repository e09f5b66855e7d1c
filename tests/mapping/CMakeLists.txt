wdt_add_test(mapping_occupancy_map_test SOURCES occupancy_map_test.cpp DEPS wdt::mapping LABEL unit)
wdt_add_test(mapping_scan_matcher_test SOURCES scan_matcher_test.cpp DEPS wdt::mapping LABEL unit)
