# One library per folder; dependencies read like DESIGN.md's layer list:
# util <- scene (plain scene graph types) <- ontology (engine, tensor, reasoner over those types) <- pipeline; ontology <- eval.
add_subdirectory(util)
add_subdirectory(image)
add_subdirectory(scene)
add_subdirectory(ontology)
add_subdirectory(pipeline)
add_subdirectory(scores)
add_subdirectory(eval)
add_subdirectory(model)
add_subdirectory(synth)
if(OGSGG_WITH_TORCH)
  add_subdirectory(train)
endif()
