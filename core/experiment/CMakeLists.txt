# The paper's experiment end to end (source -> three training sets -> train -> evaluate -> report):
# above the trainer, the synthetic world, the pipeline and inspection (its qualitative graphs).
add_library(ogsgg_experiment experiment.cpp experiment_report.cpp)
target_link_libraries(ogsgg_experiment PUBLIC ogsgg_eval ogsgg_ontology ogsgg_pipeline ogsgg_scene
  PRIVATE ogsgg_train ogsgg_synth ogsgg_inspect ogsgg_model ogsgg_util nlohmann_json::nlohmann_json)
