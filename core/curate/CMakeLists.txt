# Curation of a test set (DESIGN.md "Curation"): the review queue of likely annotation errors, agreement between
# annotators and their merge, and the errors a synthetic annotation is given on purpose to measure it. Above eval and
# ontology; no model code (scores come in).
add_library(ogsgg_curate
  acquisition.cpp
  agreement.cpp
  agreement_report.cpp
  annotation_diff.cpp
  annotation_noise.cpp
  annotator_groups.cpp
  axiom_suggestions.cpp
  box_matching.cpp
  dismissed_findings.cpp
  merge.cpp
  reliability.cpp
  vocabulary_axioms.cpp
  review.cpp
  review_report.cpp
  review_scoring.cpp)
target_link_libraries(ogsgg_curate PUBLIC ogsgg_ontology ogsgg_eval ogsgg_scene ogsgg_scores ogsgg_util PRIVATE nlohmann_json::nlohmann_json)
