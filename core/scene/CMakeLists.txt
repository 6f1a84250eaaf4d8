add_library(ogsgg_scene
  image_files.cpp
  scene_graph.cpp
  vocabulary.cpp
  formats/coco_relations.cpp
  formats/dataset_format.cpp
  formats/gqa_tags.cpp
  formats/json_support.cpp
  formats/label_studio.cpp
  formats/ogsgg_json.cpp
  formats/psg_json.cpp
  formats/teresa_format.cpp
  formats/vgsgg_h5.cpp)
target_link_libraries(ogsgg_scene PUBLIC ogsgg_util
  PRIVATE nlohmann_json::nlohmann_json simdjson::simdjson PkgConfig::HDF5)
target_compile_definitions(ogsgg_scene PRIVATE H5_USE_110_API_DEFAULT)
