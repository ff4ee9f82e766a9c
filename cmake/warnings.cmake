# One place for the project's warning flags.
add_library(propwave_warnings INTERFACE)
target_compile_options(propwave_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wcast-align
  -Wunused -Woverloaded-virtual -Wdouble-promotion -Wformat=2
  $<$<BOOL:${PROPWAVE_WERROR}>:-Werror>)
# -Wnull-dereference is left out: GCC 12 reports it inside libstdc++'s vector insertion.
# GCC 12 reports -Wrestrict false positives inside libstdc++'s string concatenation at -O2
# (GCC bug 105651); the warning is off for that compiler only.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(propwave_warnings INTERFACE -Wno-restrict)
endif()
