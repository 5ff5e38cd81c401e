# Bare-metal build of firmware/core for a Cortex-M7 with its double-precision FPU (FPv5-D16,
# hard-float ABI) with Debian's gcc-arm-none-eabi and newlib (libnewlib-arm-none-eabi,
# libstdc++-arm-none-eabi-newlib; .ci/setup installs them). Used by firmware/baremetal, the
# project of the test image, not by the top-level CMakeLists (whose host side needs an OS):
#   cmake -S firmware/baremetal --preset arm-none-eabi   (firmware/baremetal/CMakePresets.json)
# .ci/cross-arm-none-eabi builds the image and runs it under qemu-system-arm (mps2-an500).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)

# Selects newlib's and libstdc++'s thumb/v7e-m+dp/hard multilib as well as the code. The
# compiler checks take them from the *_INIT flags; firmware/baremetal adds them to every
# compile and link as well, so that a CMAKE_CXX_FLAGS given on the command line, which
# replaces the *_INIT ones, cannot build for another processor.
set(ERGOLIFT_ARM_CPU_FLAGS -mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb)
list(JOIN ERGOLIFT_ARM_CPU_FLAGS " " cpu_flags)
set(CMAKE_C_FLAGS_INIT "${cpu_flags}")
set(CMAKE_CXX_FLAGS_INIT "${cpu_flags}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${cpu_flags}")

# Without an OS no test program links before the image's own startup and linker script
# exist: the compiler checks build a static library instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# Programs (the generator, the scene writer, size, qemu) are the build machine's; libraries
# and headers newlib's. Eigen, header-only, is found by the project itself.
set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

set(ERGOLIFT_NATIVE OFF CACHE BOOL "Tune for the build machine (-march=native)")
