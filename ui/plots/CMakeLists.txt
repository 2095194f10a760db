# The analysis plots: Qt-free data (CSV tables, plots built from the core's results) and their
# Qt Charts drawing, export and dock.
set(CMAKE_AUTOMOC ON)
add_library(lidarscope_plots STATIC
  CsvTable.cpp
  Plot.cpp
  PlotBuilders.cpp
  PlotChart.cpp
  PlotsPanel.cpp
)
target_link_libraries(lidarscope_plots PUBLIC lidarscope_core Qt5::Widgets Qt5::Charts PRIVATE Qt5::Svg)
target_precompile_headers(lidarscope_plots PRIVATE <QtWidgets> <QtCharts/QChart>)
lidarscope_include_root(lidarscope_plots ui/plots)
lidarscope_warnings(lidarscope_plots)
