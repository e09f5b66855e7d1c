# Modules, lowest first. Each depends only on modules above it in this list.
# A module's sources are src/<name>/*.cpp; its public headers include/wdt/<name>/*.hpp.
find_path(WDT_XXHASH_INCLUDE xxhash.h REQUIRED)
find_library(WDT_XXHASH_LIB xxhash REQUIRED)

wdt_add_module(core DEPS Threads::Threads PRIVATE_DEPS ${WDT_XXHASH_LIB})
wdt_add_module(geometry DEPS wdt::core Eigen3::Eigen)
wdt_add_module(scene DEPS wdt::geometry PRIVATE_DEPS embree assimp::assimp yaml-cpp)
wdt_add_module(rf DEPS wdt::scene PRIVATE_DEPS embree wdt::opencv)
wdt_add_module(mapgen DEPS wdt::scene PRIVATE_DEPS wdt::opencv yaml-cpp)
wdt_add_module(floorgen DEPS wdt::rf wdt::mapgen)
wdt_add_module(mapping DEPS wdt::geometry PRIVATE_DEPS wdt::octomap)
wdt_add_module(planning DEPS wdt::scene)
wdt_add_module(nn DEPS wdt::core Eigen3::Eigen PRIVATE_DEPS nlohmann_json::nlohmann_json)
include(nn/kernels.cmake)  # the per-ISA kernel objects wdt_nn loads
wdt_add_module(sim DEPS wdt::rf wdt::mapping wdt::planning PRIVATE_DEPS embree wdt::opencv)
wdt_add_module(policy DEPS wdt::sim wdt::nn PRIVATE_DEPS nlohmann_json::nlohmann_json)
wdt_add_module(eval DEPS wdt::policy PRIVATE_DEPS wdt::opencv nlohmann_json::nlohmann_json)
wdt_add_module(telemetry DEPS wdt::geometry PRIVATE_DEPS PkgConfig::LCM wdt_lcmtypes_cpp)

add_subdirectory(apps)
if(WDT_BUILD_PYTHON AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
if(WDT_BUILD_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
