# Qt widgets by feature; the app's main window only assembles them.
add_library(ogsgg_widgets
  ontology/class_tree_model.cpp
  ontology/constraint_matrix_model.cpp
  ontology/import_tree_widget.cpp
  ontology/ontology_panel.cpp
  ontology/predicate_table_model.cpp
  ontology/rotated_header_view.cpp
  shell/main_window.cpp)
set_target_properties(ogsgg_widgets PROPERTIES AUTOMOC ON)
target_link_libraries(ogsgg_widgets PUBLIC ogsgg_defaults ogsgg_ontology Qt6::Widgets)
