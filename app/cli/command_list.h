#pragma once
// The commands of `ogsgg`: name, the module that holds it (libogsgg_cmd_<module>.so) and the one-line
// summary. The launcher's help, each module's own --help and the CLI tests read this one list.

#include <string_view>

namespace ogsgg::cli {

struct Command {
  const char* name;
  const char* module;
  const char* summary;
};

inline constexpr Command kCommands[] = {
    {"ontology", "ontology", "Inspect an OWL ontology, export its constraint tensor, reason over scenes"},
    {"dataset", "dataset", "Convert, filter, augment, split and describe scene graph datasets (OG-SGG §3.2)"},
    {"evaluate", "evaluate", "R@K / mR@K / zR@K of a model's scores, with ontology post-processing (OG-SGG §3.3, §4.4)"},
    {"vectors", "vectors", "Semantic vectors for class names (OG-SGG §3.1)"},
    {"synth", "synth", "Generate a synthetic dataset: vg-like (source) or teresa-like (robot test set)"},
    {"predict", "predict", "Run a scene graph model on a dataset's annotated boxes (predicate detection); write a score file"},
    {"detect", "detect", "Propose object boxes with a YOLO detector (Darknet or ONNX via OpenCV dnn): a pre-annotated dataset"},
    {"review", "curate", "The review queue of a dataset: likely annotation errors, ranked, with evidence and the fix each suggests"},
    {"rank", "curate", "Which images of a pool to annotate next: uncertainty, coverage, disagreement, combined or random"},
    {"agree", "agree", "Agreement of several annotators of the same images: boxes, classes (κ), triplets (F1, Krippendorff's α) with the ontology"},
    {"merge", "agree", "Several annotators' annotations merged into one dataset (majority, union or intersection), every difference listed"},
    {"inspect", "inspect", "What the studio's predict view shows for one image, as files: graphs, pruned triplets, metrics, captions, Turtle"},
    {"train", "train", "Train a scene graph network with LibTorch (OG-SGG §4.1-4.3)"},
    {"experiment", "train", "The paper's experiment end to end: prepare, train, evaluate, report (LibTorch)"},
};

/** The summary of a command of the list (a module's add_subcommand uses it); empty for another name. */
constexpr const char* commandSummary(std::string_view name) {
  for (const Command& c : kCommands)
    if (name == c.name) return c.summary;
  return "";
}

}  // namespace ogsgg::cli
