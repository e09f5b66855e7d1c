# libFuzzer targets (configure with the `fuzz` preset: clang, -DWDT_BUILD_FUZZ=ON).
# tools/fuzz_wdtm.sh builds and runs wdtm_fuzz; a short run is also registered with ctest here.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "WDT_BUILD_FUZZ needs clang (libFuzzer); fuzz targets skipped")
  return()
endif()

set(WDT_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
# Instrument the code under test (coverage feedback and sanitizers), not just the harness.
foreach(lib wdt_core wdt_nn)
  if(TARGET ${lib})
    target_compile_options(${lib} PRIVATE ${WDT_FUZZ_FLAGS})
  endif()
endforeach()

add_executable(wdtm_fuzz wdtm_fuzz.cpp)
target_link_libraries(wdtm_fuzz PRIVATE wdt::nn)
target_compile_options(wdtm_fuzz PRIVATE -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)
target_link_options(wdtm_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
wdt_set_warnings(wdtm_fuzz)

# A short run for ctest, only in fuzz builds. New inputs go to the build folder, never into the
# committed seed corpus.
if(NOT WDT_BUILD_TESTS)
  enable_testing()  # the fuzz preset turns the gtest suite off; ctest --test-dir build/fuzz/src/fuzz
endif()
set(WDT_FUZZ_WORK ${CMAKE_CURRENT_BINARY_DIR}/wdtm_corpus_ctest)
file(MAKE_DIRECTORY ${WDT_FUZZ_WORK})
add_test(NAME wdtm_fuzz_short
  COMMAND wdtm_fuzz -max_total_time=10 -rss_limit_mb=2048 -dict=${CMAKE_CURRENT_SOURCE_DIR}/wdtm.dict
          ${WDT_FUZZ_WORK} ${CMAKE_CURRENT_SOURCE_DIR}/wdtm_corpus)
set_tests_properties(wdtm_fuzz_short PROPERTIES LABELS fuzz TIMEOUT 120)
