# Thin mains. Each app lists its own file so one broken app never blocks the others.
file(GLOB app_dirs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(app_file ${app_dirs})
  include(${app_file})
endforeach()
