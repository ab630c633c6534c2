# Cross toolchain for a Cortex-M7 with the double-precision FPU (issue 12): Debian's
# gcc-arm-none-eabi with newlib (libstdc++-arm-none-eabi-newlib). Semihosting (rdimon) carries
# printf and exit to the debugger, here qemu-system-arm.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_SIZE arm-none-eabi-size)
# The compiler checks link no program (there is no startup code before ours).
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(VSA_M7_FLAGS "-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard -mthumb")
set(CMAKE_C_FLAGS_INIT "${VSA_M7_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT
    "${VSA_M7_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti")
set(CMAKE_EXE_LINKER_FLAGS_INIT "--specs=rdimon.specs -nostartfiles -Wl,--gc-sections")
