# vsa::core — the Qt-free simulation core (Eigen and Boost headers, nlohmann-json, FFTW3 for the
# measured frequency response), on the portable control core vsa::control (core/portable: the
# laws a rig's firmware runs too).
add_subdirectory(portable)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET GLOBAL fftw3)  # Debian: libfftw3-dev
find_package(Ceres REQUIRED)  # Debian: libceres-dev; the rig identification (core/src/identify*.cpp)
file(GLOB VSA_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(vsa_core STATIC ${VSA_CORE_SOURCES})
add_library(vsa::core ALIAS vsa_core)
# The simulation's inner loop is compiled on its own: in a unity batch GCC stops inlining
# plant_derivative and the control step into Simulation::advance (the batch uses up its inlining
# budget), and Figure 7 ran 40 % slower (BM_Fig7ClosedLoopFastSetting 28.9 ms against 20.7 ms).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/simulation.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(vsa_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsa_core PUBLIC vsa::control Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json
                               PRIVATE PkgConfig::FFTW3 Ceres::ceres vsa_warnings)
target_compile_definitions(vsa_core PUBLIC VSA_RESOURCE_DIR="${VSA_RESOURCE_DIR}")
set_target_properties(vsa_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_subdirectory(workbench)
