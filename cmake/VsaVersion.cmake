# The one version (project(VERSION) in the top CMakeLists.txt) plus the git revision when built
# from a checkout, read at configure time; without git or outside a checkout it is the version
# alone. core/src/build_info.cpp.in carries it into the programs (--version, Help → About).
set(VSA_VERSION_STRING ${PROJECT_VERSION})
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE vsa_git_describe OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE vsa_git_result ERROR_QUIET)
  if(vsa_git_result EQUAL 0 AND vsa_git_describe)
    set(VSA_VERSION_STRING "${PROJECT_VERSION} (git ${vsa_git_describe})")
  endif()
endif()
message(STATUS "VSA Workbench version: ${VSA_VERSION_STRING}")

# Added to vsa_core from here (not core/CMakeLists.txt's glob): it lives in the build tree.
function(vsa_add_build_info target)
  configure_file(${PROJECT_SOURCE_DIR}/core/src/build_info.cpp.in
                 ${PROJECT_BINARY_DIR}/generated/build_info.cpp @ONLY)
  target_sources(${target} PRIVATE ${PROJECT_BINARY_DIR}/generated/build_info.cpp)
endfunction()
