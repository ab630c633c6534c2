# vsa::hardware — wire protocol, transports, bench loop, virtual rig, logging (issue 5). Qt-free.
find_package(Threads REQUIRED)
find_library(VSA_MATIO_LIB matio)
find_path(VSA_MATIO_INCLUDE matio.h)

add_subdirectory(rig)

file(GLOB VSA_HARDWARE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(vsa_hardware STATIC ${VSA_HARDWARE_SOURCES})
# <asm/termbits.h> (termios2, for any bit rate) and <termios.h> define the same struct: the file
# cannot share a unity batch with another that includes <termios.h>.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/serial_baud.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_library(vsa::hardware ALIAS vsa_hardware)
target_include_directories(vsa_hardware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsa_hardware PUBLIC vsa::core vsa::rig_core Boost::headers Threads::Threads
                                   PRIVATE vsa_warnings)
if(VSA_MATIO_LIB AND VSA_MATIO_INCLUDE)
  target_include_directories(vsa_hardware SYSTEM PRIVATE ${VSA_MATIO_INCLUDE})
  target_link_libraries(vsa_hardware PRIVATE ${VSA_MATIO_LIB})
  target_compile_definitions(vsa_hardware PUBLIC VSA_HAVE_MATIO=1)
endif()
target_compile_definitions(vsa_hardware PRIVATE VSA_APP_VERSION="${PROJECT_VERSION}")
set_target_properties(vsa_hardware PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The protocol header alone, as firmware sees it: compiled without exceptions, RTTI or Boost.
add_library(vsa_protocol_check OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/check/protocol_freestanding.cpp)
target_include_directories(vsa_protocol_check PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(vsa_protocol_check PRIVATE -fno-exceptions -fno-rtti)
target_link_libraries(vsa_protocol_check PRIVATE vsa_warnings)
