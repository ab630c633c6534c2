add_subdirectory(sim)
if(VSA_BUILD_GUI)
  add_subdirectory(workbench)
endif()
