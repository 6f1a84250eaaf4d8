add_library(ogsgg_model
  semantic_vectors.cpp
  wordnet_embedding.cpp)
target_link_libraries(ogsgg_model PUBLIC ogsgg_util)
