# (a) memq:// in process, (b) file:// log, rate limiter, options: unit tests.
wdt_add_test(telemetry_publisher_test SOURCES publisher_test.cpp
  DEPS wdt::telemetry wdt_lcmtypes_cpp PkgConfig::LCM CLI11::CLI11 LABEL unit)

# (c) udpm with ttl=0 inside the test's own network namespace (root only; skipped otherwise).
add_executable(telemetry_udpm_publisher udpm_publisher.cpp)
target_link_libraries(telemetry_udpm_publisher PRIVATE wdt::telemetry)
target_include_directories(telemetry_udpm_publisher PRIVATE ${PROJECT_SOURCE_DIR}/tests)
wdt_set_warnings(telemetry_udpm_publisher)
add_test(NAME telemetry_udpm_netns
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/udpm_netns_test.sh
          $<TARGET_FILE:wdt_lcm_echo> $<TARGET_FILE:telemetry_udpm_publisher>)
set_tests_properties(telemetry_udpm_netns PROPERTIES
  LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 90 RUN_SERIAL TRUE)

# The lcm-spy jar decodes the C++ publisher's bytes (only when the jar is built).
if(TARGET wdt_lcmtypes_jar)
  add_test(NAME telemetry_java_decode
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/java_decode_test.sh
            $<TARGET_FILE:telemetry_udpm_publisher> ${WDT_LCMTYPES_JAR} ${WDT_LCM_JAR}
            ${Java_JAVAC_EXECUTABLE} ${Java_JAVA_EXECUTABLE})
  set_tests_properties(telemetry_java_decode PROPERTIES LABELS integration TIMEOUT 120)
endif()

# tools/lcm-spy for real: its window on Xvfb, fed by a wdt_bench run over udpm in the test's own
# network namespace; the screenshot is kept in build/<preset>/artifacts/lcm-spy.png. The script
# skips (77) with the reason when Xvfb, java, ImageMagick or network namespaces are missing.
if(TARGET wdt_lcmtypes_jar AND TARGET wdt_bench AND TARGET wdt_lcm_echo)
  add_test(NAME telemetry_lcm_spy
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lcm_spy_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
            $<TARGET_FILE:wdt_bench> $<TARGET_FILE:wdt_lcm_echo> ${Java_JAVAC_EXECUTABLE} ${Java_JAR_EXECUTABLE}
            ${PROJECT_BINARY_DIR}/artifacts/lcm-spy.png)
  set_tests_properties(telemetry_lcm_spy PROPERTIES
    LABELS integration SKIP_RETURN_CODE 77 TIMEOUT 240 RUN_SERIAL TRUE)
endif()
