add_library(ogsgg_util
  atomic_file.cpp
  buffered_output.cpp
  json_document.cpp
  module_path.cpp
  npy.cpp
  result.cpp
  text.cpp
  xz.cpp)
# The warnings and -march of ogsgg_defaults are the project's own; an installed consumer gets C++20 and the headers only.
target_link_libraries(ogsgg_util PUBLIC $<BUILD_INTERFACE:ogsgg_defaults> nlohmann_json::nlohmann_json PRIVATE PkgConfig::LZMA)
target_compile_features(ogsgg_util PUBLIC cxx_std_20)
target_include_directories(ogsgg_util PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/ogsgg>)
target_link_libraries(ogsgg_util PRIVATE ${CMAKE_DL_LIBS})
# The build tree's folders, and where an installed prefix keeps them relative to its bin/ (see module_path.h).
set_source_files_properties(module_path.cpp PROPERTIES COMPILE_DEFINITIONS
  "OGSGG_BUILD_MODULE_DIR=\"${OGSGG_MODULE_DIR}\";OGSGG_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";OGSGG_INSTALL_MODULE_SUBDIR=\"${OGSGG_INSTALL_MODULEDIR}\";OGSGG_INSTALL_DATA_SUBDIR=\"${OGSGG_INSTALL_DATADIR}\"")
