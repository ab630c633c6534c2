# vsa::widgets — the Qt 6 pieces of the workbench: plots, panels, the simulation worker, the window.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets PrintSupport Svg Concurrent)
find_package(QCustomPlotQt6 REQUIRED)

# One sub-folder per room (docs/architecture.md): plots/, panels/, bench/, window/.
file(GLOB_RECURSE VSA_WIDGETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/include/vsa/widgets/*.hpp)
add_library(vsa_widgets STATIC ${VSA_WIDGETS_SOURCES})
add_library(vsa::widgets ALIAS vsa_widgets)
set_target_properties(vsa_widgets PROPERTIES AUTOMOC ON)
target_include_directories(vsa_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vsa_widgets
                      PUBLIC vsa::core vsa::hardware vsa::workbench_model Qt6::Widgets Qt6::PrintSupport Qt6::Svg Qt6::Concurrent
                             QCustomPlotQt6::QCustomPlotQt6
                      PRIVATE vsa_warnings)
