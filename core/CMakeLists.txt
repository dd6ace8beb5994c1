add_library(gwcore STATIC
  src/driving_command.cpp
  src/dtype.cpp
  src/mapped_file.cpp
  src/oriented_box.cpp
  src/safetensors.cpp
  src/scene.cpp
  src/scene_json.cpp
  src/scene_summary.cpp
  src/scene_validation.cpp
)
target_include_directories(gwcore PUBLIC include PRIVATE src)
target_link_libraries(gwcore PUBLIC nlohmann_json::nlohmann_json)
