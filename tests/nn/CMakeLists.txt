wdt_add_test(nn_model_test SOURCES model_test.cpp DEPS wdt::nn nlohmann_json::nlohmann_json LABEL unit)
wdt_add_test(nn_alloc_test SOURCES alloc_test.cpp DEPS wdt::nn nlohmann_json::nlohmann_json LABEL unit)
