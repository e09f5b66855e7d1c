wdt_add_test(rf_materials_test SOURCES materials_test.cpp DEPS wdt::rf LABEL unit)
wdt_add_test(rf_tracer_test SOURCES tracer_test.cpp DEPS wdt::rf LABEL unit)
wdt_add_test(rf_field_test SOURCES field_test.cpp DEPS wdt::rf LABEL unit)
