# wdt_vslam_cost: camera frames, CPU and results per episode of the vision navigators (and any
# other method) on real maps, one thread (bench/micro/vslam_cost.cpp).
wdt_missing_dep(missing wdt::eval)
if(NOT missing)
  add_executable(wdt_vslam_cost ${CMAKE_CURRENT_LIST_DIR}/vslam_cost.cpp)
  target_link_libraries(wdt_vslam_cost PRIVATE wdt::eval)
  wdt_set_warnings(wdt_vslam_cost)
endif()
