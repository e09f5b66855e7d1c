# `pip install .` (pyproject.toml) into a fresh venv, and a tiny episode with the installed module.
if(TARGET wdt_python)
  add_test(NAME pip_install
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pip_install_test.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
            ${CMAKE_CURRENT_BINARY_DIR}/pip_install ${PROJECT_BINARY_DIR}-pip ${Python3_EXECUTABLE})
  set_tests_properties(pip_install PROPERTIES LABELS integration TIMEOUT 900)
endif()
