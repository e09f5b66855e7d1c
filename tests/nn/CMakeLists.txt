wdt_add_test(nn_model_test SOURCES model_test.cpp DEPS wdt::nn nlohmann_json::nlohmann_json LABEL unit)
wdt_add_test(nn_alloc_test SOURCES alloc_test.cpp DEPS wdt::nn nlohmann_json::nlohmann_json LABEL unit)
wdt_add_test(nn_isa_test SOURCES isa_test.cpp DEPS wdt::nn nlohmann_json::nlohmann_json LABEL unit)

# The parity and hand-computed tests again under each forced kernel level (a level the CPU lacks
# skips), and the selection tests under each, so the environment override is exercised end to end.
foreach(level builtin v2 v3 v4)
  if(TARGET nn_model_test)
    gtest_discover_tests(nn_model_test TEST_PREFIX "isa_${level}." TEST_FILTER "Parity*:NnOps*"
      PROPERTIES LABELS unit ENVIRONMENT WDT_NN_ISA=${level} DISCOVERY_TIMEOUT 60)
  endif()
  if(TARGET nn_isa_test)
    gtest_discover_tests(nn_isa_test TEST_PREFIX "isa_${level}." TEST_FILTER "NnIsa.DefaultFollowsTheEnvironment"
      PROPERTIES LABELS unit ENVIRONMENT WDT_NN_ISA=${level} DISCOVERY_TIMEOUT 60)
  endif()
endforeach()
