wdt_add_test(core_test SOURCES rng_test.cpp thread_pool_test.cpp file_io_test.cpp DEPS wdt::core wdt::geometry LABEL unit)
