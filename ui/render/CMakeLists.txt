# lidarscope_render: VTK scene, colouring and offscreen images. No Qt (the CLI's `render` links it).
add_library(lidarscope_render STATIC
  CloudScene.cpp
  LegendBar.cpp
  EllipsoidGlyphs.cpp
  ObjectLayer.cpp
  ObstacleLayer.cpp
  OffscreenRender.cpp
  FilesBeside.cpp
  LabelColors.cpp
  PointColoring.cpp
  XDisplay.cpp
)
find_package(X11 REQUIRED)  # the display check (libx11-dev comes with libvtk9-dev)
target_link_libraries(lidarscope_render
  PUBLIC lidarscope_core VTK::CommonCore VTK::RenderingCore
  PRIVATE VTK::CommonDataModel VTK::FiltersSources VTK::IOImage VTK::RenderingAnnotation
          VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingUI VTK::InteractionStyle X11::X11)
vtk_module_autoinit(TARGETS lidarscope_render MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType
                    VTK::RenderingUI VTK::InteractionStyle)
lidarscope_include_root(lidarscope_render ui/render)
lidarscope_warnings(lidarscope_render)
