# The application's libraries: render/ (VTK only) and the Qt widgets around it.
add_subdirectory(render)
add_subdirectory(plots)

set(CMAKE_AUTOMOC ON)
add_library(lidarscope_ui STATIC
  Analysis.cpp
  CloudView.cpp
  ConfusionView.cpp
  Descriptions.cpp
  EllipsoidControls.cpp
  ExportDialog.cpp
  ParameterChange.cpp
  ScreenshotDialog.cpp
  HierarchyBuilder.cpp
  MainWindow.cpp
  MainWindowAnalysis.cpp
  MainWindowColors.cpp
  MainWindowFrames.cpp
  FramePlayback.cpp
  FramesPanel.cpp
  MainWindowVisibility.cpp
  ColorScalePanel.cpp
  ValueHistogram.cpp
  VisibilityChange.cpp
  MainWindowDetail.cpp
  MainWindowDocks.cpp
  MainWindowExport.cpp
  MainWindowObjects.cpp
  ObjectsPanel.cpp
  MainWindowSession.cpp
  MainWindowTraining.cpp
  ParametersPanel.cpp
  PlaybackController.cpp
  PlaybackPanel.cpp
  TaskRunner.cpp
)
target_link_libraries(lidarscope_ui
  PUBLIC lidarscope_render lidarscope_plots Qt5::Widgets VTK::GUISupportQt
  PRIVATE Qt5::Concurrent VTK::RenderingOpenGL2 VTK::InteractionStyle)
# Qt and VTK headers dominate the compile time of these few files.
target_precompile_headers(lidarscope_ui PRIVATE <QtWidgets> <QVTKOpenGLNativeWidget.h>)
lidarscope_include_root(lidarscope_ui ui)
lidarscope_warnings(lidarscope_ui)
