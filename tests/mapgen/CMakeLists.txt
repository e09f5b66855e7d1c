wdt_add_test(mapgen_generator_test SOURCES generator_test.cpp DEPS wdt::mapgen LABEL unit)
wdt_add_test(mapgen_writer_test SOURCES writer_test.cpp DEPS wdt::mapgen LABEL unit)
wdt_add_test(mapgen_assemblies_test SOURCES assemblies_test.cpp DEPS wdt::mapgen LABEL unit)

# The committed maps/ must be exactly what the pipeline makes: regenerate A..U into a temporary
# folder with wdt_mapgen, choose the categorised targets with wdt_targets (when it is built), and
# compare every file byte for byte.
if(TARGET wdt_mapgen_cli)
  set(_wdt_targets_arg "")
  if(TARGET wdt_targets)
    set(_wdt_targets_arg -DTARGETS=$<TARGET_FILE:wdt_targets>)
  endif()
  add_test(NAME mapgen_regenerate_committed_maps
           COMMAND ${CMAKE_COMMAND} -DMODE=regen -DTOOL=$<TARGET_FILE:wdt_mapgen_cli> ${_wdt_targets_arg}
                   -DMAPS=${PROJECT_SOURCE_DIR}/maps -DWORK=${CMAKE_CURRENT_BINARY_DIR}/regen
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
  set_tests_properties(mapgen_regenerate_committed_maps PROPERTIES LABELS integration TIMEOUT 600)
  add_test(NAME mapgen_check_committed_maps
           COMMAND ${CMAKE_COMMAND} -DMODE=check -DTOOL=$<TARGET_FILE:wdt_mapgen_cli>
                   -DMAPS=${PROJECT_SOURCE_DIR}/maps -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
  set_tests_properties(mapgen_check_committed_maps PROPERTIES LABELS integration TIMEOUT 300)
  add_test(NAME mapgen_cli_bad_input
           COMMAND ${CMAKE_COMMAND} -DMODE=bad -DTOOL=$<TARGET_FILE:wdt_mapgen_cli>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bad -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
  set_tests_properties(mapgen_cli_bad_input PROPERTIES LABELS unit TIMEOUT 60)
endif()
