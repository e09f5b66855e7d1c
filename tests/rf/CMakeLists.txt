wdt_add_test(rf_materials_test SOURCES materials_test.cpp DEPS wdt::rf LABEL unit)
wdt_add_test(rf_tracer_test SOURCES tracer_test.cpp DEPS wdt::rf LABEL unit)
wdt_add_test(rf_diffraction_test SOURCES diffraction_test.cpp DEPS wdt::rf LABEL unit)
wdt_add_test(rf_field_test SOURCES field_test.cpp DEPS wdt::rf LABEL unit)
# Every committed map's target categories against the tracer (forward trace, target -> start).
wdt_add_test(rf_map_targets_test SOURCES map_targets_test.cpp DEPS wdt::rf LABEL integration)
wdt_add_test(rf_stack_test SOURCES stack_test.cpp DEPS wdt::rf LABEL unit)
wdt_add_test(rf_layers_tracer_test SOURCES layers_tracer_test.cpp DEPS wdt::rf LABEL unit)
wdt_add_test(rf_power_bounds_test SOURCES power_bounds_test.cpp DEPS wdt::rf LABEL unit)
