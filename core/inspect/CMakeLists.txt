# Inspection of one image, for the studio and `ogsgg inspect` alike: a loaded model's scores, the baseline
# vs OG-SGG comparison, captions, Turtle, and the one Graphviz renderer. Above eval and model.
add_library(ogsgg_inspect dataset_evaluation.cpp image_comparison.cpp loaded_model.cpp scene_graph_layout.cpp triplet_suggestions.cpp)
target_link_libraries(ogsgg_inspect PUBLIC ogsgg_eval ogsgg_model ogsgg_ontology ogsgg_scene ogsgg_scores PRIVATE ogsgg_util PkgConfig::GVC)
