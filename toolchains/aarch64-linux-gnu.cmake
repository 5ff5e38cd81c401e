# Cross build for aarch64 Linux robot computers with Debian's cross compiler
# (g++-aarch64-linux-gnu) and the target's libraries from Debian's arm64 multiarch packages
# (dpkg --add-architecture arm64; .ci/setup installs both). No sysroot: multiarch puts the
# arm64 libraries in /usr/lib/aarch64-linux-gnu beside the build machine's, and the cross
# compiler searches there. Programs and tests run under qemu-aarch64 (Debian's qemu-user):
# ctest and gtest_discover_tests prefix the emulator.
#
# The build machine's generator writes the kernels, and its ergolift-can-plan the drives'
# table: ERGOLIFT_HOST_BIN names the folder of a native build's programs (default build/bin
# of this checkout; cmake --build build --target ergolift-codegen ergolift-can-plan).
# CMakePresets.json's preset aarch64 uses this file with ERGOLIFT_FIRMWARE_ONLY and the
# firmware's tests (ERGOLIFT_TEST_SET=firmware).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
# -L /: the loader and glibc of the arm64 multiarch packages (libc6:arm64), the same glibc as
# the arm64 libraries beside it. Not -L /usr/aarch64-linux-gnu: that loader is the cross
# packages' glibc (2.36-8cross1), which would then load multiarch's newer libc.so.6 from the
# library cache; the two disagree on the loader's private data, and the first pthread_create
# loops forever in it.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L /)

# Programs (idlc, the generator) are the build machine's; libraries and packages the target's.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)

# Debian 12's libyaml-cpp-dev is not Multi-Arch: same, so its arm64 package would remove the
# amd64 one the native build needs. Its headers are the same on every architecture, and the
# arm64 runtime library (libyaml-cpp0.7:arm64) installs beside the amd64 one: the package
# file in aarch64-linux-gnu/ joins the two. An installed libyaml-cpp-dev:arm64 wins.
if(NOT EXISTS /usr/lib/aarch64-linux-gnu/cmake/yaml-cpp/yaml-cpp-config.cmake)
  set(yaml-cpp_DIR ${CMAKE_CURRENT_LIST_DIR}/aarch64-linux-gnu CACHE PATH
      "yaml-cpp's package: the arm64 runtime library with the build machine's headers")
endif()

# Binaries for any aarch64 robot computer, never tuned to the build machine.
set(ERGOLIFT_NATIVE OFF CACHE BOOL "Tune for the build machine (-march=native)")
