# Score tables of a scene graph model (what networks write and evaluation reads): below model and eval,
# so a model can produce scores without depending on the evaluation.
add_library(ogsgg_scores score_table.cpp sgb_predictions.cpp)
target_link_libraries(ogsgg_scores PUBLIC ogsgg_scene ogsgg_util PRIVATE nlohmann_json::nlohmann_json simdjson::simdjson PkgConfig::LIBZIP)
