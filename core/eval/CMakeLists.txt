add_library(ogsgg_eval
  evaluation.cpp
  metrics.cpp
  post_processor.cpp
  score_table.cpp)
target_link_libraries(ogsgg_eval PUBLIC ogsgg_ontology ogsgg_scene
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::LIBZIP Threads::Threads)
