# The project's warning flags, one list for the main build and the win64 cross build
# (adams/windows): an INTERFACE target bushing_warnings that a target links privately.
# BUSHING_WARNINGS_AS_ERRORS adds -Werror.
add_library(bushing_warnings INTERFACE)
target_compile_options(bushing_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                                                  -Wconversion -Wno-sign-conversion)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports false -Wrestrict positives inside std::string at -O3 (GCC bug 105329).
  target_compile_options(bushing_warnings INTERFACE -Wno-restrict)
endif()
if(BUSHING_WARNINGS_AS_ERRORS)
  target_compile_options(bushing_warnings INTERFACE -Werror)
endif()
