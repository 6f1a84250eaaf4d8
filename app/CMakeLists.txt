# ogsgg: a launcher that links nothing but the C++ runtime (and the module lookup of core/util), and one module per command group
# (libogsgg_cmd_<group>.so in lib/), loaded for that command alone; see app/cli/command_module.h.
add_executable(ogsgg cli/main.cpp)
target_link_libraries(ogsgg PRIVATE ogsgg_defaults ogsgg_util ${CMAKE_DL_LIBS})
target_compile_definitions(ogsgg PRIVATE OGSGG_VERSION="${PROJECT_VERSION}")

# ogsgg_add_command_module(<group> SOURCES ... LIBS ...)
function(ogsgg_add_command_module group)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  set(target ogsgg_cmd_${group})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE ogsgg_defaults CLI11::CLI11 nlohmann_json::nlohmann_json ${ARG_LIBS})
  set_target_properties(${target} PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY "${OGSGG_MODULE_DIR}" CXX_VISIBILITY_PRESET hidden)
  # The static core libraries' symbols stay inside the module: its one export is ogsgg_command_main, and
  # the loader has thousands fewer symbols to bind at start-up.
  target_link_options(${target} PRIVATE LINKER:--exclude-libs,ALL)
  add_dependencies(ogsgg ${target})  # `ogsgg <command>` in the build tree always finds a current module
  set_property(GLOBAL APPEND PROPERTY OGSGG_COMMAND_MODULES ${target})  # installed by cmake/OgsggInstall.cmake
endfunction()

ogsgg_add_command_module(ontology SOURCES cli/ontology_command.cpp LIBS ogsgg_curate ogsgg_ontology ogsgg_scene)
ogsgg_add_command_module(dataset SOURCES cli/dataset_command.cpp LIBS ogsgg_pipeline ogsgg_ontology ogsgg_scene)
ogsgg_add_command_module(evaluate SOURCES cli/evaluate_command.cpp cli/model_paths.cpp LIBS ogsgg_eval ogsgg_model ogsgg_ontology ogsgg_pipeline ogsgg_scene)
ogsgg_add_command_module(inspect SOURCES cli/inspect_command.cpp cli/model_paths.cpp LIBS ogsgg_inspect ogsgg_pipeline ogsgg_scene ogsgg_ontology ogsgg_util)
ogsgg_add_command_module(predict SOURCES cli/predict_command.cpp cli/model_paths.cpp LIBS ogsgg_model ogsgg_scores ogsgg_scene)
ogsgg_add_command_module(detect SOURCES cli/detect_command.cpp LIBS ogsgg_detect ogsgg_scene ogsgg_util)
ogsgg_add_command_module(vectors SOURCES cli/vectors_command.cpp LIBS ogsgg_model ogsgg_scene)
ogsgg_add_command_module(synth SOURCES cli/synth_command.cpp LIBS ogsgg_synth ogsgg_curate ogsgg_pipeline ogsgg_scene)
ogsgg_add_command_module(curate SOURCES cli/review_command.cpp cli/model_paths.cpp LIBS ogsgg_curate ogsgg_model ogsgg_scores ogsgg_ontology ogsgg_scene)
ogsgg_add_command_module(agree SOURCES cli/agree_command.cpp LIBS ogsgg_curate ogsgg_ontology ogsgg_scene)
if(OGSGG_WITH_TORCH)
  ogsgg_add_command_module(train SOURCES cli/train_command.cpp cli/experiment_command.cpp cli/distributed_flags.cpp cli/model_paths.cpp LIBS ogsgg_train ogsgg_experiment ogsgg_model ogsgg_eval ogsgg_scene)
else()
  message(STATUS "No LibTorch: the train module is not built; `ogsgg train` and `ogsgg experiment` say so (every other command works)")
endif()

if(OGSGG_BUILD_GUI)
  add_executable(ogsgg-studio studio/main.cpp)
  target_link_libraries(ogsgg-studio PRIVATE ogsgg_defaults ogsgg_widgets Qt6::Widgets)
endif()
