# wdt_mapping_step_speed: the mapping step's fast paths against their reference paths, as ratios
# measured in one run on the real test floors (bench/micro/mapping_step_speed.cpp).
wdt_missing_dep(missing wdt::sim)
if(NOT missing)
  add_executable(wdt_mapping_step_speed ${CMAKE_CURRENT_LIST_DIR}/mapping_step_speed.cpp)
  target_link_libraries(wdt_mapping_step_speed PRIVATE wdt::sim)
  target_compile_definitions(wdt_mapping_step_speed PRIVATE WDT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  wdt_set_warnings(wdt_mapping_step_speed)
endif()
