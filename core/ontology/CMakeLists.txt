add_library(ogsgg_ontology
  constraint_export.cpp
  constraint_tensor.cpp
  dataset_reasoning.cpp
  ontology.cpp
  import_resolver.cpp
  ontology_builder.cpp
  ontology_loader.cpp
  ontology_report.cpp
  pair_predicates.cpp
  rdf_graph.cpp
  reasoner.cpp
  restriction_rules.cpp
  scene_binding.cpp)
target_link_libraries(ogsgg_ontology
  PUBLIC ogsgg_util ogsgg_scene
  PRIVATE PkgConfig::RAPTOR2 PkgConfig::LIBXML2 nlohmann_json::nlohmann_json)
