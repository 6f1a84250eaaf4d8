add_library(ogsgg_util
  atomic_file.cpp
  buffered_output.cpp
  json_document.cpp
  npy.cpp
  result.cpp
  text.cpp
  xz.cpp)
target_link_libraries(ogsgg_util PUBLIC ogsgg_defaults nlohmann_json::nlohmann_json PRIVATE PkgConfig::LZMA)
