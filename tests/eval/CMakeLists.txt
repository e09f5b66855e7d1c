wdt_add_test(eval_metrics_test SOURCES metrics_test.cpp DEPS wdt::eval LABEL unit)
wdt_add_test(eval_map_list_test SOURCES map_list_test.cpp DEPS wdt::eval LABEL unit)
wdt_add_test(eval_anatomy_test SOURCES anatomy_test.cpp DEPS wdt::eval LABEL unit)
wdt_add_test(eval_paired_test SOURCES paired_test.cpp DEPS wdt::eval LABEL unit)
wdt_add_test(eval_shards_test SOURCES shards_test.cpp DEPS wdt::eval LABEL unit)
wdt_add_test(eval_bench_regression_test SOURCES bench_regression_test.cpp DEPS wdt::eval LABEL regression)
if(TARGET wdt_bench)
  add_test(NAME wdt_bench_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/wdt_bench_cli_test.sh
           $<TARGET_FILE:wdt_bench> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/wdt_bench_cli
           $<$<TARGET_EXISTS:wdt_lcm_echo>:$<TARGET_FILE:wdt_lcm_echo>>)
  set_tests_properties(wdt_bench_cli PROPERTIES LABELS integration)
  add_test(NAME wdt_bench_hardening COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/wdt_bench_hardening_test.sh
           $<TARGET_FILE:wdt_bench> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/wdt_bench_hardening)
  set_tests_properties(wdt_bench_hardening PROPERTIES LABELS integration TIMEOUT 300)
endif()
if(TARGET wdt_bench)
  add_test(NAME wdt_bench_shard COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/wdt_bench_shard_test.sh
           $<TARGET_FILE:wdt_bench> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/wdt_bench_shard)
  set_tests_properties(wdt_bench_shard PROPERTIES LABELS integration TIMEOUT 300)
endif()
