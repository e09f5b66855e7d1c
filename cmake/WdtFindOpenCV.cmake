# Debian ships OpenCVConfig.cmake only in the meta package libopencv-dev, which drags in VTK and
# Qt. WDT needs core, imgproc and imgcodecs alone, so find those component packages directly.
find_path(WDT_OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
add_library(wdt_opencv_iface INTERFACE)
target_include_directories(wdt_opencv_iface SYSTEM INTERFACE ${WDT_OPENCV_INCLUDE_DIR})
foreach(component core imgproc imgcodecs)
  find_library(WDT_OPENCV_${component}_LIBRARY opencv_${component} REQUIRED)
  target_link_libraries(wdt_opencv_iface INTERFACE ${WDT_OPENCV_${component}_LIBRARY})
endforeach()
add_library(wdt::opencv ALIAS wdt_opencv_iface)
message(STATUS "OpenCV (core, imgproc, imgcodecs): ${WDT_OPENCV_INCLUDE_DIR}")
