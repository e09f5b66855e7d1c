# bench/micro/<module>_bench.cpp: Google Benchmark micro-benchmarks, one executable per file,
# registered by bench/micro/CMakeLists.txt. wdt_bench (the evaluation benchmark) is in bench/.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/micro/CMakeLists.txt)
  add_subdirectory(micro)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/wdt_bench.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/wdt_bench.cmake)
endif()
