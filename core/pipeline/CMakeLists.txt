add_library(ogsgg_pipeline
  augmenter.cpp
  dataset_filter.cpp
  dataset_stats.cpp
  prepare.cpp
  model_predictions.cpp
  predicate_map.cpp
  stratifier.cpp)
target_link_libraries(ogsgg_pipeline PUBLIC ogsgg_ontology ogsgg_scene ogsgg_scores PRIVATE tomlplusplus::tomlplusplus Threads::Threads)
