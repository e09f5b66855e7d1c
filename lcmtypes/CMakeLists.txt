# LCM message types (docs/telemetry.md). Each file <name>.lcm holds one struct wdt_lcm.<name>.
#  - wdt_lcmtypes_cpp: header-only INTERFACE target with the lcm-gen --cpp headers
#    (#include "wdt_lcm/step_t.hpp"), generated into the build folder.
#  - wdt_lcmtypes_jar: ${PROJECT_BINARY_DIR}/lcmtypes/wdt_lcmtypes.jar, the classes lcm-spy needs to
#    decode the messages; built by default when a JDK and lcm.jar are found.
find_program(WDT_LCM_GEN lcm-gen)
if(NOT WDT_LCM_GEN)
  message(FATAL_ERROR "lcm-gen not found: install liblcm-bin (tools/setup/apt-packages.txt)")
endif()

file(GLOB wdt_lcm_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
list(SORT wdt_lcm_files)
set(wdt_lcm_package wdt_lcm)
set(cpp_dir ${CMAKE_CURRENT_BINARY_DIR}/cpp)
set(java_dir ${CMAKE_CURRENT_BINARY_DIR}/java)

set(cpp_headers)
set(java_sources)
foreach(lcm_file ${wdt_lcm_files})
  get_filename_component(type_name ${lcm_file} NAME_WE)
  list(APPEND cpp_headers ${cpp_dir}/${wdt_lcm_package}/${type_name}.hpp)
  list(APPEND java_sources ${java_dir}/src/${wdt_lcm_package}/${type_name}.java)
endforeach()

# C++ headers. All types are generated in one call so cross-references resolve.
add_custom_command(
  OUTPUT ${cpp_headers}
  COMMAND ${WDT_LCM_GEN} --cpp --cpp-std=c++11 --cpp-hpath ${cpp_dir} ${wdt_lcm_files}
  DEPENDS ${wdt_lcm_files}
  COMMENT "lcm-gen --cpp: wdt_lcm types"
  VERBATIM)
add_custom_target(wdt_lcmtypes_cpp_gen DEPENDS ${cpp_headers})
add_library(wdt_lcmtypes_cpp INTERFACE)
# SYSTEM: generated code is not held to the project's warning flags.
target_include_directories(wdt_lcmtypes_cpp SYSTEM INTERFACE ${cpp_dir})
target_link_libraries(wdt_lcmtypes_cpp INTERFACE PkgConfig::LCM)
# LCM 1.3's lcm_coretypes.h decodes float/double through int32_t*/int64_t* casts; under strict
# aliasing GCC -O2 may drop those stores (decoded doubles read back as 0), so every user of the
# generated headers is compiled without that assumption.
target_compile_options(wdt_lcmtypes_cpp INTERFACE -fno-strict-aliasing)
add_dependencies(wdt_lcmtypes_cpp wdt_lcmtypes_cpp_gen)

# Java classes for lcm-spy.
find_package(Java COMPONENTS Development QUIET)
find_file(WDT_LCM_JAR lcm.jar PATHS /usr/share/java /usr/local/share/java NO_DEFAULT_PATH)
if(Java_FOUND AND Java_JAVAC_EXECUTABLE AND Java_JAR_EXECUTABLE AND WDT_LCM_JAR)
  set(jar_file ${CMAKE_CURRENT_BINARY_DIR}/wdt_lcmtypes.jar)
  add_custom_command(
    OUTPUT ${jar_file}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${java_dir}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${java_dir}/src ${java_dir}/classes
    COMMAND ${WDT_LCM_GEN} --java --jpath ${java_dir}/src ${wdt_lcm_files}
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${WDT_LCM_JAR}
            -d ${java_dir}/classes ${java_sources}
    COMMAND ${Java_JAR_EXECUTABLE} cf ${jar_file} -C ${java_dir}/classes .
    DEPENDS ${wdt_lcm_files}
    COMMENT "lcm-gen --java + javac + jar: ${jar_file}"
    VERBATIM)
  add_custom_target(wdt_lcmtypes_jar ALL DEPENDS ${jar_file})
  set(WDT_LCMTYPES_JAR ${jar_file} CACHE INTERNAL "jar with the wdt_lcm classes for lcm-spy")
  message(STATUS "LCM types: lcm-spy jar ${jar_file} (classpath ${WDT_LCM_JAR})")
else()
  message(STATUS "LCM types: no JDK (javac, jar) or lcm.jar found; wdt_lcmtypes.jar is not built "
                 "and lcm-spy cannot decode WDT messages (install default-jdk-headless liblcm-java)")
endif()
