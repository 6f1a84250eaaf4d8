# One library per folder; dependencies read like DESIGN.md's layer list:
# util <- scene (plain scene graph types) <- ontology (engine, tensor, reasoner over those types) <- pipeline;
# scene <- scores (score tables and files) <- eval (post-processing, metrics; also above ontology) and model;
# eval + model <- inspect (one image compared, drawn, exported); train (LibTorch) above model;
# detect (YOLO proposals through OpenCV dnn) above scene and pipeline;
# experiment above train, synth, pipeline and inspect.
add_subdirectory(util)
add_subdirectory(image)
add_subdirectory(scene)
add_subdirectory(ontology)
add_subdirectory(pipeline)
add_subdirectory(scores)
add_subdirectory(eval)
add_subdirectory(model)
add_subdirectory(inspect)
add_subdirectory(curate)
add_subdirectory(detect)
add_subdirectory(synth)
if(OGSGG_WITH_TORCH)
  add_subdirectory(train)
  add_subdirectory(experiment)
endif()
