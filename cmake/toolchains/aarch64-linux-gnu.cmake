# Cross-compiling for 64-bit Arm Linux with Debian's cross toolchain, the tests run under
# qemu-user (docs/platforms.md; .ci/aarch64 uses it):
#   cmake -S . -B build-aarch64 --toolchain cmake/toolchains/aarch64-linux-gnu.cmake
# Debian installs the arm64 builds of the dependencies (libtbb-dev:arm64, ...) into the host's
# multiarch paths (/usr/lib/aarch64-linux-gnu, headers in /usr/include), which the cross compiler
# searches by itself and find_package searches through CMAKE_LIBRARY_ARCHITECTURE; header-only
# packages (Eigen, doctest) are shared with the host.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)

# Programs (the host's cmake helpers, python) from the host; libraries and packages of the
# target only from its multiarch directories, never the host's x86-64 ones.
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu /)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# ctest (and try_run) start target programs through qemu with the cross toolchain's loader and
# C library (/usr/aarch64-linux-gnu, what they were linked against), libtbb from the multiarch
# directory. The cross C library must come first on the path: libtbb12:arm64 pulls in Debian's
# libc6:arm64, a different build of glibc that the host's ld.so.cache names, and a program that
# loads the cross ld.so with that libc hangs in its first pthread_create.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L /usr/aarch64-linux-gnu
    -E LD_LIBRARY_PATH=/usr/aarch64-linux-gnu/lib:/usr/lib/aarch64-linux-gnu)
