// `ogsgg detect`: a YOLO detector (Darknet or ONNX, through OpenCV dnn) over a folder of images, written as a
// pre-annotated og-sgg JSON dataset: boxes with their confidences, classes through an optional class map,
// no triplets. The studio opens it for review; `ogsgg evaluate --detections` scores scene graphs on it.

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>

#include "app/cli/command_error.h"
#include "app/cli/command_list.h"
#include "app/cli/command_module.h"
#include "app/cli/progress_bar.h"
#include "core/detect/detect_images.h"
#include "core/detect/dnn_detector.h"
#include "core/scene/formats/ogsgg_json.h"

namespace ogsgg::cli {
namespace {

struct Options {
  DetectorOptions detector;
  std::string classMap, mapName = "teresa", unmapped = "drop", images, out, names;
  std::string size;
};

int run(Options o) {
  if (!o.size.empty()) {
    const size_t x = o.size.find('x');
    try {
      o.detector.inputWidth = std::stoi(o.size.substr(0, x));
      o.detector.inputHeight = x == std::string::npos ? o.detector.inputWidth : std::stoi(o.size.substr(x + 1));
    } catch (...) {
      return fail(makeError("--size: expected W or WxH, e.g. 640 or 640x480"));
    }
  }
  if (o.unmapped != "drop" && o.unmapped != "keep") return fail(makeError("--unmapped: expected drop or keep"));
  if (!o.names.empty() && std::filesystem::weakly_canonical(o.names) == std::filesystem::weakly_canonical(o.out))
    return fail(makeError("--names-out: " + o.names + " is the dataset's own file (-o); give the names file another name"));
  auto files = imageFilesIn(o.images);
  if (!files) return fail(files.error());
  auto detector = DnnDetector::load(o.detector);
  if (!detector) return fail(detector.error());
  auto loadedLabels = DetectorLabels::load((*detector)->classNames(), o.classMap, o.mapName);
  if (!loadedLabels) return fail(loadedLabels.error());
  const DetectorLabels& labels = *loadedLabels;
  const auto start = std::chrono::steady_clock::now();
  auto ds = detectImages(**detector, labels, *files, o.unmapped == "keep" ? Unmapped::Keep : Unmapped::Drop, {1, progressBar("detect")});
  if (!ds) return fail(ds.error());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string names = o.names.empty() ? namesPathFor(o.out) : o.names;  // <stem>-names.json, where readers look first
  if (auto s = writeOgsggJson(*ds, o.out, names); !s) return fail(s.error());
  size_t boxes = 0;
  for (const SceneGraph& g : ds->images) boxes += g.objects.size();
  std::cerr << "wrote " << o.out << " and " << names << ": " << ds->images.size() << " images, " << boxes << " proposals (" << yoloHeadName((*detector)->head())
            << " head, input " << (*detector)->inputWidth() << "x" << (*detector)->inputHeight() << ", " << labels.mappedCount() << " of "
            << labels.detectorNames.size() << " detector classes mapped); " << std::fixed << std::setprecision(1)
            << static_cast<double>(ds->images.size()) / std::max(seconds, 1e-9) << " images/s\n";
  return 0;
}

void addDetectCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("detect", commandSummary("detect"));
  cmd->add_option("--detector", o->detector.model, "the network: a Darknet .cfg (with --weights) or an .onnx export (YOLOv5- or YOLOv8-style head)")
      ->required();
  cmd->add_option("--weights", o->detector.weights, "Darknet .weights");
  cmd->add_option("--names", o->detector.names, "the detector's class names, one a line (coco.names style)")->required();
  cmd->add_option("--class-map", o->classMap, "TOML with [<map-name>.class_map]: dataset class = [detector classes]");
  cmd->add_option("--map-name", o->mapName, "the class map's table name (default teresa)");
  cmd->add_option("--unmapped", o->unmapped, "detections of classes the map does not name: drop (default) or keep under the detector's name");
  cmd->add_option("--conf", o->detector.decode.confidence, "confidence threshold (default 0.25)");
  cmd->add_option("--nms", o->detector.decode.nms, "IoU threshold of class-wise non-maximum suppression (default 0.45)");
  cmd->add_option("--size", o->size, "network input W or WxH, multiples of 32 (default: the .cfg's [net], 640 for ONNX)");
  cmd->add_option("--images", o->images, "folder of images (.png, .jpg, ...)")->required();
  cmd->add_option("-o,--output", o->out, "the dataset to write (og-sgg JSON, .json or .json.xz)")->required();
  cmd->add_option("--names-out", o->names, "its names file (default <stem>-names.json beside it)");
  cmd->callback([o, &exitCode] { exitCode = run(*o); });
}

}  // namespace
}  // namespace ogsgg::cli

OGSGG_COMMAND_MODULE(ogsgg::cli::addDetectCommand)
