# The runtime's numeric kernels (src/nn/kernels.cpp) once more per x86-64 level, as shared
# objects wdt_nn_kernels_<level>.so that the library loads when the CPU runs them
# (include/wdt/nn/kernels.hpp). The copy inside wdt_nn, built with the project's flags, is the
# baseline. Each object is self-contained (Eigen only) and exports one symbol: hidden visibility,
# -Bsymbolic and a version script keep its Eigen instantiations, compiled for AVX2 or AVX-512,
# from ever being picked by the linker for anyone else (the ODR hazard of mixing -march copies).
if(NOT TARGET wdt_nn)
  return()
endif()
include(CheckCXXCompilerFlag)

set(WDT_NN_KERNEL_OUTPUT_DIR ${PROJECT_BINARY_DIR}/lib/wdt)
set(wdt_nn_kernel_levels "")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  foreach(level v2 v3 v4)
    check_cxx_compiler_flag(-march=x86-64-${level} WDT_CXX_HAS_MARCH_X86_64_${level})
    if(WDT_CXX_HAS_MARCH_X86_64_${level})
      list(APPEND wdt_nn_kernel_levels ${level})
    endif()
  endforeach()
endif()
message(STATUS "wdt: nn kernel objects: ${wdt_nn_kernel_levels}")

foreach(level v2 v3 v4)
  string(TOUPPER ${level} LEVEL)
  if(NOT level IN_LIST wdt_nn_kernel_levels)
    list(APPEND wdt_nn_kernel_defs WDT_NN_KERNEL_HAVE_${LEVEL}=0)
    continue()
  endif()
  list(APPEND wdt_nn_kernel_defs WDT_NN_KERNEL_HAVE_${LEVEL}=1)
  set(t wdt_nn_kernels_${level})
  add_library(${t} MODULE ${CMAKE_CURRENT_SOURCE_DIR}/nn/kernels.cpp)
  set_target_properties(${t} PROPERTIES
    PREFIX "" OUTPUT_NAME wdt_nn_kernels_${level} LIBRARY_OUTPUT_DIRECTORY ${WDT_NN_KERNEL_OUTPUT_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nn/kernels.map)
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${t} PRIVATE Eigen3::Eigen)
  target_compile_definitions(${t} PRIVATE WDT_NN_KERNEL_OBJECT="${level}")
  # After the project's -march on the command line, so this one wins.
  target_compile_options(${t} PRIVATE -march=x86-64-${level})
  if(level STREQUAL "v4" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 bug 105593: its own avx512fintrin.h (`__m512 __Y = __Y;`) warns inside Eigen.
    target_compile_options(${t} PRIVATE -Wno-uninitialized -Wno-maybe-uninitialized)
  endif()
  target_link_options(${t} PRIVATE -Wl,-Bsymbolic -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/nn/kernels.map)
  wdt_set_warnings(${t})
  # Whatever links the runtime gets its kernel objects built too.
  add_dependencies(wdt_nn ${t})
  if(WDT_BUILD_PYTHON)
    install(TARGETS ${t} LIBRARY DESTINATION wdt COMPONENT python)  # beside the module wdt/_native*.so
  endif()
endforeach()

set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/nn/kernel_select.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  ${wdt_nn_kernel_defs} WDT_NN_KERNEL_BUILD_DIR="${WDT_NN_KERNEL_OUTPUT_DIR}")
target_link_libraries(wdt_nn PRIVATE ${CMAKE_DL_LIBS})
