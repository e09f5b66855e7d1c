wdt_add_test(core_test SOURCES rng_test.cpp thread_pool_test.cpp file_io_test.cpp DEPS wdt::core wdt::geometry LABEL unit)
wdt_add_test(core_cli_test SOURCES cli_test.cpp DEPS wdt::core CLI11::CLI11 LABEL unit)
