add_library(ogsgg_eval
  bootstrap.cpp
  detection_recall.cpp
  evaluation.cpp
  incremental_evaluation.cpp
  metrics.cpp
  post_processor.cpp)
target_link_libraries(ogsgg_eval PUBLIC ogsgg_ontology ogsgg_scene ogsgg_scores
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
