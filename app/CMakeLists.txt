find_package(CLI11 REQUIRED)

add_executable(lidarscope-cli
  cli/main.cpp
  cli/CliSupport.cpp
  cli/InfoCommand.cpp
  cli/ConvertCommand.cpp
  cli/FeaturesCommand.cpp
  cli/BenchSupportCommand.cpp
  cli/CompareSupportCommand.cpp
  cli/ClassifierChoice.cpp
  cli/ClassifyCommand.cpp
  cli/EvalCommand.cpp
  cli/ModelOptions.cpp
  cli/TrainCommand.cpp
  cli/ScaleOptions.cpp
  cli/ScalesCommand.cpp
  cli/ScaleEvalCommand.cpp
  cli/SyntheticCommand.cpp
  cli/NdtCommand.cpp
  cli/NdtEvalCommand.cpp
  cli/PlaybackCommand.cpp
)
target_link_libraries(lidarscope-cli PRIVATE lidarscope_core CLI11::CLI11 nlohmann_json::nlohmann_json)
lidarscope_warnings(lidarscope-cli)
if(LIDARSCOPE_BUILD_UI)
  target_sources(lidarscope-cli PRIVATE cli/RenderCommand.cpp)
  target_link_libraries(lidarscope-cli PRIVATE lidarscope_render)
  target_compile_definitions(lidarscope-cli PRIVATE LIDARSCOPE_WITH_RENDER)
endif()
if(LIDARSCOPE_BUILD_UI)
  add_executable(lidarscope gui/main.cpp)
  target_link_libraries(lidarscope PRIVATE lidarscope_ui)
  lidarscope_warnings(lidarscope)
endif()
