# Warnings are errors for all project code; third-party headers are included as SYSTEM.
add_library(vsa_warnings INTERFACE)
target_compile_options(vsa_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                              -Wold-style-cast -Woverloaded-virtual -Werror)
# The presets build in unity batches (CMAKE_UNITY_BUILD: several sources in one
# translation unit, about 2.8x less compile time, for issue 19's 30-minute test command). There a
# source's anonymous-namespace type used as a member of one of its classes looks to GCC like a
# header's type (it is not in the main file), a false -Wsubobject-linkage: each source is still
# included once.
if(CMAKE_UNITY_BUILD)
  target_compile_options(vsa_warnings INTERFACE -Wno-subobject-linkage)
endif()
# GCC 12 at -O3 reports a -Wrestrict in libstdc++'s own std::string code (GCC bug 105329, fixed in
# 13) once a unity batch inlines enough string operations together (tests/core's third batch).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(vsa_warnings INTERFACE -Wno-restrict)
endif()
