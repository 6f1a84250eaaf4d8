# The documents the studio opens, without any widget: the annotation dataset (edits, undo, autosave,
# live validation) and the project file. Qt Core and Gui only; the fuzz targets link this alone.
add_library(ogsgg_document
  annotate/annotation_document.cpp
  annotate/edit_command.cpp
  shell/project_file.cpp)
set_target_properties(ogsgg_document PROPERTIES AUTOMOC ON)
target_link_libraries(ogsgg_document PUBLIC ogsgg_defaults ogsgg_curate ogsgg_ontology ogsgg_scene ogsgg_model Qt6::Gui)

# Qt widgets by feature; the app's main window only assembles them.
add_library(ogsgg_widgets
  annotate/annotate_workspace.cpp
  annotate/annotation_canvas.cpp
  annotate/annotation_models.cpp
  annotate/choice_popup.cpp
  assist/assist_actions.cpp
  assist/assist_controller.cpp
  compare/compare_actions.cpp
  compare/compare_panel.cpp
  predict/comparison_view.cpp
  predict/dataset_evaluation_view.cpp
  predict/import_predictions_dialog.cpp
  predict/predict_panel.cpp
  predict/prediction_runner.cpp
  predict/scene_graph_view.cpp
  ontology/class_tree_model.cpp
  ontology/constraint_matrix_model.cpp
  ontology/import_tree_widget.cpp
  ontology/ontology_panel.cpp
  ontology/predicate_table_model.cpp
  ontology/restriction_list_widget.cpp
  ontology/rotated_header_view.cpp
  review/review_panel.cpp
  review/review_runner.cpp
  review/review_table_model.cpp
  shell/key_sheet.cpp
  shell/main_window.cpp)
set_target_properties(ogsgg_widgets PROPERTIES AUTOMOC ON)
target_link_libraries(ogsgg_widgets PUBLIC ogsgg_defaults ogsgg_document ogsgg_ontology ogsgg_pipeline ogsgg_scene ogsgg_eval ogsgg_model ogsgg_inspect ogsgg_detect ogsgg_image Qt6::Widgets Qt6::Concurrent Qt6::Charts)
