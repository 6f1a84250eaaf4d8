# libFuzzer targets for every reader of outside data (OGSGG_FUZZ=ON, with clang). Each links the
# fuzzer runtime; the libraries under test carry -fsanitize=fuzzer-no-link,address,undefined from the
# top level. Seeds: tests/fuzz/corpus/<target>/ (made by scripts/fuzz.sh from the repo's own files).
function(ogsgg_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;DEFINES" ${ARGN})
  add_executable(fuzz_${name} ${ARG_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE ogsgg_defaults ${ARG_LIBS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${name} PRIVATE ${ARG_DEFINES})
endfunction()

ogsgg_add_fuzzer(rdfxml SOURCES fuzz_rdf.cpp LIBS ogsgg_ontology DEFINES OGSGG_FUZZ_SYNTAX=0)
ogsgg_add_fuzzer(turtle SOURCES fuzz_rdf.cpp LIBS ogsgg_ontology DEFINES OGSGG_FUZZ_SYNTAX=1)
ogsgg_add_fuzzer(ntriples SOURCES fuzz_rdf.cpp LIBS ogsgg_ontology DEFINES OGSGG_FUZZ_SYNTAX=2)
ogsgg_add_fuzzer(catalog SOURCES fuzz_catalog.cpp LIBS ogsgg_ontology)
ogsgg_add_fuzzer(ogsgg_json SOURCES fuzz_ogsgg_json.cpp LIBS ogsgg_scene)
ogsgg_add_fuzzer(teresa SOURCES fuzz_teresa.cpp LIBS ogsgg_scene)
ogsgg_add_fuzzer(vgsgg SOURCES fuzz_vgsgg.cpp LIBS ogsgg_scene)
ogsgg_add_fuzzer(gqa_tags SOURCES fuzz_gqa_tags.cpp LIBS ogsgg_scene)
ogsgg_add_fuzzer(name_map SOURCES fuzz_name_map.cpp LIBS ogsgg_pipeline)
ogsgg_add_fuzzer(npy SOURCES fuzz_npy.cpp LIBS ogsgg_util)
ogsgg_add_fuzzer(scores SOURCES fuzz_scores.cpp LIBS ogsgg_scores)
ogsgg_add_fuzzer(safetensors SOURCES fuzz_safetensors.cpp LIBS ogsgg_model)
ogsgg_add_fuzzer(vectors SOURCES fuzz_vectors.cpp LIBS ogsgg_model)
# The studio's own files (Qt Core and Gui, no widgets): only when the GUI is built.
if(TARGET ogsgg_document)
  ogsgg_add_fuzzer(project SOURCES fuzz_project.cpp LIBS ogsgg_document)
  ogsgg_add_fuzzer(autosave SOURCES fuzz_autosave.cpp LIBS ogsgg_document DEFINES OGSGG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
