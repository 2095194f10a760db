# The application's libraries: render/ (VTK only) and the Qt widgets around it.
add_subdirectory(render)
