# Warnings are errors for all project code; third-party headers are included as SYSTEM.
add_library(vsa_warnings INTERFACE)
target_compile_options(vsa_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                              -Wold-style-cast -Woverloaded-virtual -Werror)
