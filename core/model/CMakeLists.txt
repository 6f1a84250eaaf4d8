find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc dnn)
add_library(ogsgg_model
  box_mask.cpp
  feature_backbone.cpp
  mask_branch.cpp
  model_layers.cpp
  model_scores.cpp
  model_spec.cpp
  safetensors.cpp
  scene_graph_model.cpp
  semantic_vectors.cpp
  vrd_rans.cpp
  wordnet_embedding.cpp)
target_link_libraries(ogsgg_model PUBLIC ogsgg_scores ogsgg_scene ogsgg_util PRIVATE ogsgg_image Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads opencv_core opencv_imgproc opencv_dnn)
target_include_directories(ogsgg_model PRIVATE ${OpenCV_INCLUDE_DIRS})
