# Cross-compiling for 64-bit Windows with MinGW-w64 (Debian g++-mingw-w64-x86-64), used by
# the win64 build of the FIESUB library (adams/windows). The posix thread model: GCC 12's
# win32 model has no std::mutex, which the library's registry uses; with -static the
# winpthreads runtime is linked in, so the DLL needs Windows system DLLs only.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR x86_64)
set(BUSHING_MINGW_TRIPLE x86_64-w64-mingw32)
set(CMAKE_C_COMPILER ${BUSHING_MINGW_TRIPLE}-gcc-posix)
set(CMAKE_CXX_COMPILER ${BUSHING_MINGW_TRIPLE}-g++-posix)
set(CMAKE_RC_COMPILER ${BUSHING_MINGW_TRIPLE}-windres)
set(CMAKE_FIND_ROOT_PATH /usr/${BUSHING_MINGW_TRIPLE})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
