wdt_add_test(scene_mesh_test SOURCES mesh_test.cpp DEPS wdt::scene LABEL unit)
wdt_add_test(scene_floor_grid_test SOURCES floor_grid_test.cpp DEPS wdt::scene LABEL unit)
wdt_add_test(scene_map_file_test SOURCES map_file_test.cpp DEPS wdt::scene LABEL unit)
