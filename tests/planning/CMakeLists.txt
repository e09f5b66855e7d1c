wdt_add_test(planning_fewest_actions_test SOURCES fewest_actions_test.cpp DEPS wdt::planning LABEL unit)
wdt_add_test(planning_local_planner_test SOURCES local_planner_test.cpp DEPS wdt::planning LABEL unit)
wdt_add_test(planning_frontiers_test SOURCES frontiers_test.cpp DEPS wdt::planning LABEL unit)
wdt_add_test(planning_global_goal_test SOURCES global_goal_test.cpp DEPS wdt::planning LABEL unit)
