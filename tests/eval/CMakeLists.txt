wdt_add_test(eval_metrics_test SOURCES metrics_test.cpp DEPS wdt::eval LABEL unit)
wdt_add_test(eval_map_list_test SOURCES map_list_test.cpp DEPS wdt::eval LABEL unit)
