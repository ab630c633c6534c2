# vsa::workbench_model — the workbench without its widgets: the study document, the live run's
# thread, the study's re-runs, sessions, lessons and CSV export. Must not link Qt (VsaQtFree).
find_package(Threads REQUIRED)
file(GLOB VSA_WORKBENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(vsa_workbench_model STATIC ${VSA_WORKBENCH_SOURCES})
add_library(vsa::workbench_model ALIAS vsa_workbench_model)
target_include_directories(vsa_workbench_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsa_workbench_model PUBLIC vsa::core Threads::Threads nlohmann_json::nlohmann_json
                                          PRIVATE vsa_warnings)
set_target_properties(vsa_workbench_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
# .mat logs for read_logs (imported_log.hpp): libmatio, as the bench's .mat export (hardware/).
find_library(VSA_MATIO_LIB matio)
find_path(VSA_MATIO_INCLUDE matio.h)
if(VSA_MATIO_LIB AND VSA_MATIO_INCLUDE)
  target_include_directories(vsa_workbench_model SYSTEM PRIVATE ${VSA_MATIO_INCLUDE})
  target_link_libraries(vsa_workbench_model PRIVATE ${VSA_MATIO_LIB})
  target_compile_definitions(vsa_workbench_model PUBLIC VSA_HAVE_MATIO=1)
endif()
