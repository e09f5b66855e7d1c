# Helpers that keep every module and test registered the same way.

set(WDT_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wnon-virtual-dtor -Wold-style-cast -Woverloaded-virtual)

function(wdt_set_warnings target)
  target_compile_options(${target} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${WDT_WARNINGS}>)
endfunction()

if(WDT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Sets out to the first wdt:: target among the arguments that does not exist (or "").
function(wdt_missing_dep out)
  set(${out} "" PARENT_SCOPE)
  foreach(dep ${ARGN})
    if(dep MATCHES "^wdt::" AND NOT TARGET ${dep})
      set(${out} ${dep} PARENT_SCOPE)
      return()
    endif()
  endforeach()
endfunction()

# wdt_add_module(NAME DEPS <wdt modules and targets>)
# Sources: src/<NAME>/*.cpp; public headers: include/wdt/<NAME>/. Target wdt_<NAME>, alias wdt::<NAME>.
function(wdt_add_module name)
  cmake_parse_arguments(ARG "" "" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)
    return()  # module not written yet
  endif()
  wdt_missing_dep(missing ${ARG_DEPS} ${ARG_PRIVATE_DEPS})
  if(missing)
    message(STATUS "wdt: module ${name} skipped: ${missing} is not built yet")
    return()
  endif()
  add_library(wdt_${name} STATIC ${sources})
  add_library(wdt::${name} ALIAS wdt_${name})
  target_include_directories(wdt_${name}
    PUBLIC ${PROJECT_SOURCE_DIR}/include
    PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(wdt_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  wdt_set_warnings(wdt_${name})
endfunction()

# wdt_add_test(NAME SOURCES ... DEPS ... LABEL unit|integration|regression)
# Registers each gtest case with ctest, with the label and WDT_SOURCE_DIR / WDT_TEST_DATA set.
function(wdt_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  wdt_missing_dep(missing ${ARG_DEPS})
  if(missing)
    message(STATUS "wdt: test ${name} skipped: ${missing} is not built yet")
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    WDT_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WDT_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data"
    WDT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  wdt_set_warnings(${name})
  gtest_discover_tests(${name}
    PROPERTIES LABELS ${ARG_LABEL}
    DISCOVERY_TIMEOUT 60)
endfunction()

# wdt_add_app(NAME SOURCES ... DEPS ...): a thin main in src/apps.
function(wdt_add_app name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  wdt_missing_dep(missing ${ARG_DEPS})
  if(missing)
    message(STATUS "wdt: app ${name} skipped: ${missing} is not built yet")
    return()
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} CLI11::CLI11)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  wdt_set_warnings(${name})
endfunction()
