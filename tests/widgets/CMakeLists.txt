# QtTest GUI tests, run offscreen.
function(ogsgg_add_gui_test name)
  set(target "test_widgets_${name}")
  add_executable(${target} ${name}_test.cpp)
  set_target_properties(${target} PROPERTIES AUTOMOC ON)
  target_link_libraries(${target} PRIVATE ogsgg_defaults ogsgg_widgets Qt6::Test)
  target_compile_definitions(${target} PRIVATE OGSGG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME widgets/${name} COMMAND ${target} WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(widgets/${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 180)
endfunction()

ogsgg_add_gui_test(ontology_window)
ogsgg_add_gui_test(annotate)
ogsgg_add_gui_test(predict)
ogsgg_add_gui_test(project_file)
ogsgg_add_gui_test(assist_document)
ogsgg_add_gui_test(assisted_annotation)
ogsgg_add_gui_test(first_hour)
ogsgg_add_gui_test(review)
ogsgg_add_gui_test(compare)
target_link_libraries(test_widgets_assisted_annotation PRIVATE ogsgg_test_networks)
# It measures the UI thread's longest pause: alone, so another test's threads do not take its cores.
set_tests_properties(widgets/assisted_annotation PROPERTIES RUN_SERIAL TRUE)
target_compile_definitions(test_widgets_predict PRIVATE OGSGG_CLI="$<TARGET_FILE:ogsgg>")
add_dependencies(test_widgets_predict ogsgg)

# One smoke launch of the real app: it starts, loads the sample ontology, saves a screenshot and exits.
set(smoke_png "${CMAKE_CURRENT_BINARY_DIR}/smoke.png")
add_test(NAME widgets/studio_smoke
  COMMAND sh -c "rm -f '${smoke_png}' && '$<TARGET_FILE:ogsgg-studio>' '${PROJECT_SOURCE_DIR}/ontologies/teresa.owl' --screenshot '${smoke_png}' && test -s '${smoke_png}'")
set_tests_properties(widgets/studio_smoke PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# Hermetic: an autosave beside the sample data and a user's recent projects change nothing (issue 16).
add_test(NAME widgets/hermetic
  COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/hermetic_check.sh" "${PROJECT_SOURCE_DIR}"
          $<TARGET_FILE:test_widgets_annotate> $<TARGET_FILE:test_widgets_predict> $<TARGET_FILE:test_widgets_ontology_window>)
set_tests_properties(widgets/hermetic PROPERTIES RUN_SERIAL TRUE TIMEOUT 400)
