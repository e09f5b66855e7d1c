wdt_add_test(policy_navigator_test SOURCES navigator_test.cpp DEPS wdt::eval LABEL unit)
