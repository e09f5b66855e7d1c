wdt_add_test(policy_navigator_test SOURCES navigator_test.cpp DEPS wdt::eval LABEL unit)
wdt_add_test(policy_bump_memory_test SOURCES bump_memory_test.cpp DEPS wdt::policy LABEL unit)
