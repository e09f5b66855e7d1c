wdt_add_test(eval_metrics_test SOURCES metrics_test.cpp DEPS wdt::eval LABEL unit)
