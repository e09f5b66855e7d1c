wdt_add_app(wdt_targets SOURCES ${CMAKE_CURRENT_LIST_DIR}/wdt_targets.cpp DEPS wdt::floorgen)
# GCC 12 reports a false -Wnull-dereference inside CLI11's string splitting (inlined at -O2).
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/wdt_targets.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
