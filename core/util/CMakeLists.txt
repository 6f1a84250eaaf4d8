add_library(ogsgg_util
  atomic_file.cpp
  buffered_output.cpp
  json_document.cpp
  module_path.cpp
  npy.cpp
  result.cpp
  text.cpp
  xz.cpp)
target_link_libraries(ogsgg_util PUBLIC ogsgg_defaults nlohmann_json::nlohmann_json PRIVATE PkgConfig::LZMA)
target_link_libraries(ogsgg_util PRIVATE ${CMAKE_DL_LIBS})
set_source_files_properties(module_path.cpp PROPERTIES COMPILE_DEFINITIONS "OGSGG_BUILD_MODULE_DIR=\"${OGSGG_MODULE_DIR}\"")
