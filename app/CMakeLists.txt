find_package(CLI11 REQUIRED)

# What every command-line executable shares: option groups, reading clouds, errors, signals.
add_library(lidarscope_cli_common STATIC
  cli/CliSupport.cpp
  cli/ClassifierChoice.cpp
  cli/ModelOptions.cpp
  cli/ScaleOptions.cpp
)
target_link_libraries(lidarscope_cli_common PUBLIC lidarscope_core CLI11::CLI11 nlohmann_json::nlohmann_json)
lidarscope_include_root(lidarscope_cli_common app/cli)
lidarscope_warnings(lidarscope_cli_common)

add_executable(lidarscope-cli
  cli/main.cpp
  cli/RenderDelegate.cpp
  cli/InfoCommand.cpp
  cli/ConvertCommand.cpp
  cli/FeaturesCommand.cpp
  cli/BenchSupportCommand.cpp
  cli/CompareSupportCommand.cpp
  cli/ClassifyCommand.cpp
  cli/EvalCommand.cpp
  cli/TrainCommand.cpp
  cli/ScalesCommand.cpp
  cli/ScaleEvalCommand.cpp
  cli/SyntheticCommand.cpp
  cli/NdtCommand.cpp
  cli/NdtEvalCommand.cpp
  cli/PlaybackCommand.cpp
  cli/TileCommand.cpp
  cli/MergeCommand.cpp
  cli/JoinComponentsCommand.cpp
  cli/ObjectsCommand.cpp
)
target_link_libraries(lidarscope-cli PRIVATE lidarscope_cli_common)
lidarscope_warnings(lidarscope-cli)
if(LIDARSCOPE_BUILD_UI)
  # `lidarscope-cli render` runs this executable beside it: only rendering loads VTK (its 70-odd
  # shared libraries cost every other command about 60 ms of start-up).
  add_executable(lidarscope-render cli/RenderMain.cpp cli/RenderCommand.cpp)
  target_link_libraries(lidarscope-render PRIVATE lidarscope_cli_common lidarscope_render)
  lidarscope_warnings(lidarscope-render)
  add_dependencies(lidarscope-cli lidarscope-render)
endif()
if(LIDARSCOPE_BUILD_UI)
  add_executable(lidarscope gui/main.cpp)
  target_link_libraries(lidarscope PRIVATE lidarscope_ui)
  lidarscope_warnings(lidarscope)
endif()
