# Install rules of the Python package `wdt` (component "python"), used by `pip install .`
# (pyproject.toml, scikit-build-core installs into the wheel's platlib): the native module
# wdt/_native*.so and the pure-Python files of src/python/wdt. The build tree's own copy,
# build/<preset>/python/wdt, stays what tools/run.sh puts on the venv's path.
if(TARGET wdt_python)
  install(TARGETS wdt_python LIBRARY DESTINATION wdt COMPONENT python)
  file(GLOB wdt_python_files CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/python/wdt/*.py)
  install(FILES ${wdt_python_files} DESTINATION wdt COMPONENT python)
endif()
