# Use ccache when the machine has it: rebuilds on two cores are the bottleneck.
find_program(VSA_CCACHE ccache)
if(VSA_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${VSA_CCACHE})
endif()
