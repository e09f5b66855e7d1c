wdt_add_test(sim_world_test SOURCES world_test.cpp DEPS wdt::sim LABEL unit)
