find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(ogsgg_model
  box_mask.cpp
  model_scores.cpp
  safetensors.cpp
  scene_graph_model.cpp
  semantic_vectors.cpp
  wordnet_embedding.cpp)
target_link_libraries(ogsgg_model PUBLIC ogsgg_eval ogsgg_scene ogsgg_util PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads)
