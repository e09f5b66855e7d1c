# The Python module `wdt` (package folder build/<preset>/python/wdt): thin pybind11 bindings,
# one file per subsystem (*.cpp here), each registering itself with WDT_PY_PART.
file(GLOB binding_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(wdt_python MODULE ${binding_sources})
set_target_properties(wdt_python PROPERTIES OUTPUT_NAME _native
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/wdt)
target_include_directories(wdt_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
set(wdt_py_libs)
foreach(m core geometry scene rf mapgen floorgen mapping planning nn sim policy eval)
  if(TARGET wdt_${m})
    list(APPEND wdt_py_libs wdt::${m})
  endif()
endforeach()
target_link_libraries(wdt_python PRIVATE ${wdt_py_libs})
# Pure-Python part of the package, copied beside the native module.
file(GLOB py_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/wdt/*.py)
foreach(f ${py_files})
  get_filename_component(fname ${f} NAME)
  configure_file(${f} ${PROJECT_BINARY_DIR}/python/wdt/${fname} COPYONLY)
endforeach()
