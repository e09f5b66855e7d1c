wdt_add_test(sim_world_test SOURCES world_test.cpp DEPS wdt::sim LABEL unit)
wdt_add_test(sim_sensors_test SOURCES sensors_test.cpp DEPS wdt::sim LABEL unit)
wdt_add_test(sim_vec_env_test SOURCES vec_env_test.cpp DEPS wdt::sim LABEL unit)
wdt_add_test(sim_observation_test SOURCES observation_test.cpp DEPS wdt::sim LABEL unit)
