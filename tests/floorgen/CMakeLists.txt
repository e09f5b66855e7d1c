wdt_add_test(floorgen_generated_floors_test SOURCES generated_floors_test.cpp DEPS wdt::floorgen LABEL integration)
