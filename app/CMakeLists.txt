add_executable(ogsgg cli/main.cpp cli/dataset_command.cpp cli/evaluate_command.cpp cli/ontology_command.cpp
  cli/predict_command.cpp cli/synth_command.cpp cli/vectors_command.cpp)
target_link_libraries(ogsgg PRIVATE ogsgg_defaults ogsgg_eval ogsgg_model ogsgg_synth ogsgg_pipeline ogsgg_ontology ogsgg_scene CLI11::CLI11 nlohmann_json::nlohmann_json)

target_compile_definitions(ogsgg PRIVATE OGSGG_DATA_DIR="${PROJECT_SOURCE_DIR}")
if(OGSGG_WITH_TORCH)
  target_sources(ogsgg PRIVATE cli/train_command.cpp cli/experiment_command.cpp)
  target_link_libraries(ogsgg PRIVATE ogsgg_train)
  target_compile_definitions(ogsgg PRIVATE OGSGG_WITH_TORCH)
endif()

if(OGSGG_BUILD_GUI)
  add_executable(ogsgg-studio studio/main.cpp)
  target_link_libraries(ogsgg-studio PRIVATE ogsgg_defaults ogsgg_widgets Qt6::Widgets)
  target_compile_definitions(ogsgg-studio PRIVATE OGSGG_DATA_DIR="${PROJECT_SOURCE_DIR}")
endif()
