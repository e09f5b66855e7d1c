wdt_add_test(planning_fewest_actions_test SOURCES fewest_actions_test.cpp DEPS wdt::planning LABEL unit)
