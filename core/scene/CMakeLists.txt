add_library(ogsgg_scene
  scene_graph.cpp
  vocabulary.cpp
  formats/ogsgg_json.cpp)
target_link_libraries(ogsgg_scene PUBLIC ogsgg_util PRIVATE nlohmann_json::nlohmann_json)
