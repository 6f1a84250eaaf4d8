#include "core/detect/dnn_detector.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/dnn.hpp>

#include "core/detect/darknet_cfg.h"
#include "core/detect/detector_labels.h"
#include "core/detect/onnx_check.h"
#include "core/util/text.h"

namespace ogsgg {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  if (s.size() < suffix.size()) return false;
  std::string tail = s.substr(s.size() - suffix.size());
  for (char& c : tail) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return tail == suffix;
}

// width= and height= of a Darknet .cfg's [net] section (0 when absent).
void netSize(const std::string& cfg, int& width, int& height) {
  std::string section;
  size_t start = 0;
  while (start < cfg.size()) {
    size_t end = cfg.find('\n', start);
    if (end == std::string::npos) end = cfg.size();
    const std::string line = trim(std::string_view(cfg).substr(start, end - start));
    start = end + 1;
    if (line.empty() || line[0] == '#' || line[0] == ';') continue;
    if (line[0] == '[') {
      section = line;
      continue;
    }
    if (section != "[net]" && section != "[network]") continue;
    const size_t eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = trim(std::string_view(line).substr(0, eq)), value = trim(std::string_view(line).substr(eq + 1));
    int v = 0;
    try {
      v = std::stoi(value);
    } catch (...) {
      continue;
    }
    if (key == "width") width = v;
    if (key == "height") height = v;
  }
}

// What went wrong, in a sentence of ours: OpenCV's exception text carries its version, a source path, a line and
// an error code ("OpenCV(4.6.0) /build/...:1234: error: (-215:Assertion failed) ... in function ..."); its `err`
// member is the failed check alone.
std::string openCvReason(const cv::Exception& e) {
  const std::string check = trim(e.err);
  if (e.code == cv::Error::StsNoMem) return "not enough memory";
  return check.empty() ? std::string("OpenCV refused it") : "OpenCV's check \"" + printable(check, 160) + "\" failed";
}

// OpenCV prints its own "[ERROR:0@...]" lines to the terminal as it reads a network; a library says nothing itself.
void silenceOpenCv() {
  static const bool once = [] {
    cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
    return true;
  }();
  (void)once;
}

}  // namespace

struct DnnDetector::Net {
  cv::dnn::Net net;
  std::vector<std::string> outputs;
};

DnnDetector::~DnnDetector() = default;

Status DetectorOptions::check() const {
  if (model.empty()) return makeError("detector: no model file given");
  if (names.empty()) return makeError("names: no class names file given");
  if (endsWith(model, ".cfg") && weights.empty()) return makeError("weights: a Darknet .cfg needs its .weights");
  if (!endsWith(model, ".cfg") && !endsWith(model, ".onnx")) return makeError("detector: " + model + ": expected a Darknet .cfg or an .onnx file");
  if (inputWidth < 0 || inputHeight < 0 || inputWidth > 8192 || inputHeight > 8192 || inputWidth % 32 || inputHeight % 32)
    return makeError("input size: width and height must be multiples of 32 up to 8192");
  if (!(decode.confidence >= 0 && decode.confidence <= 1)) return makeError("conf: must be from 0 to 1");
  if (!(decode.nms >= 0 && decode.nms <= 1)) return makeError("nms: must be from 0 to 1");
  return okStatus();
}

Result<std::unique_ptr<DnnDetector>> DnnDetector::load(const DetectorOptions& o) {
  if (Status st = o.check(); !st) return st.error();
  auto names = readClassNames(o.names);
  if (!names) return names.error();
  const bool darknet = endsWith(o.model, ".cfg");
  std::string cfg;
  for (const std::string& f : darknet ? std::vector<std::string>{o.model, o.weights} : std::vector<std::string>{o.model})
    if (const std::string why = fileProblem(f); !why.empty()) return makeFileError(f, why);
  if (darknet && !readTextFile(o.model, cfg)) return makeFileError(o.model, readProblem(o.model));
  if (darknet) {
    if (Status st = checkDarknetCfg(o.model, cfg); !st) return st.error();  // before OpenCV, which trusts it
  } else {
    std::string onnx;
    if (!readFile(o.model, onnx)) return makeFileError(o.model, readProblem(o.model));
    if (Status st = checkOnnxModel(o.model, onnx); !st) return st.error();
  }
  std::unique_ptr<DnnDetector> d(new DnnDetector);
  d->m_names = std::move(names).value();
  d->m_decode = o.decode;
  d->m_file = o.model;
  d->m_width = o.inputWidth;
  d->m_height = o.inputHeight;
  if (darknet && (d->m_width == 0 || d->m_height == 0)) {
    int w = 0, h = 0;
    netSize(cfg, w, h);
    if (d->m_width == 0) d->m_width = w;
    if (d->m_height == 0) d->m_height = h;
    if (d->m_width <= 0 || d->m_height <= 0 || d->m_width > 8192 || d->m_height > 8192)
      return makeFileError(o.model, "[net] has no usable width and height (give --size)");
  }
  if (d->m_width == 0) d->m_width = 640;
  if (d->m_height == 0) d->m_height = 640;
  d->m_net = std::make_unique<Net>();
  silenceOpenCv();
  try {
    d->m_net->net = darknet ? cv::dnn::readNetFromDarknet(o.model, o.weights) : cv::dnn::readNetFromONNX(o.model);
    if (d->m_net->net.empty()) return makeFileError(o.model, "OpenCV read no network from it");
    d->m_net->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
    d->m_net->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
    d->m_net->outputs = d->m_net->net.getUnconnectedOutLayersNames();
    if (darknet) {
      // OpenCV reads a .weights file without checking its length: one cut short, or of another network, would
      // give garbage. Every parameter blob but the [yolo]/[region] anchors comes from the file, in order.
      size_t parameters = 0;
      for (const std::string& name : d->m_net->net.getLayerNames()) {
        cv::Ptr<cv::dnn::Layer> layer = d->m_net->net.getLayer(name);
        if (layer->type == "Region") continue;
        for (const cv::Mat& blob : layer->blobs) parameters += blob.total();
      }
      std::error_code ec;
      const auto bytes = std::filesystem::file_size(o.weights, ec);
      int32_t version[2] = {0, 0};
      std::ifstream(o.weights, std::ios::binary).read(reinterpret_cast<char*>(version), sizeof version);
      // Darknet's rule: a 64-bit "seen" counter from version 0.2 on (the version is the file's: any int32 values).
      const int64_t version10 = int64_t{version[0]} * 10 + version[1];
      const size_t header = version10 >= 2 && version[0] < 1000 && version[1] < 1000 ? 20 : 16;
      if (ec || bytes < header || (bytes - header) != parameters * sizeof(float))
        return makeFileError(o.weights, "holds " + std::to_string(ec || bytes < header ? 0 : (bytes - header) / sizeof(float)) + " parameters, but " +
                                            o.model + " needs " + std::to_string(parameters) + " (cut short, or the weights of another network?)");
    }
  } catch (const cv::Exception& e) {
    return makeFileError(darknet ? o.model + " + " + o.weights : o.model, "the network cannot be built from it: " + openCvReason(e));
  } catch (const std::bad_alloc&) {  // a hostile .cfg (filters=1e9) fails to allocate
    return makeFileError(darknet ? o.model + " + " + o.weights : o.model, "the network it describes is too large to allocate");
  } catch (const std::exception&) {  // std::out_of_range from an index the importer did not check
    return makeFileError(darknet ? o.model + " + " + o.weights : o.model, "the network cannot be built from it: it is inconsistent (an index out of range)");
  }
  // One pass on a grey image: a weights file that does not fit its .cfg, or outputs that do not fit the names, fail here.
  auto first = d->detect(cv::Mat(d->m_height, d->m_width, CV_8UC3, cv::Scalar::all(114)));
  if (!first) return makeFileError(o.model, first.error().what() + " (names: " + o.names + ")");
  return d;
}

Result<std::vector<Detection>> DnnDetector::detect(const cv::Mat& bgr) {
  if (bgr.empty() || bgr.type() != CV_8UC3) return makeError("detect: expected an 8-bit colour image");
  const Letterbox lb = Letterbox::fit(bgr.cols, bgr.rows, m_width, m_height);
  std::vector<cv::Mat> outs;
  try {
    const cv::Mat blob = cv::dnn::blobFromImage(lb.apply(bgr), 1.0 / 255, cv::Size(), cv::Scalar(), /*swapRB=*/true, /*crop=*/false);
    m_net->net.setInput(blob);
    m_net->net.forward(outs, m_net->outputs);
  } catch (const cv::Exception& e) {
    return makeFileError(m_file, "the network cannot be run on this image: " + openCvReason(e));
  } catch (const std::bad_alloc&) {
    return makeFileError(m_file, "the network cannot be run on this image: not enough memory");
  } catch (const std::exception&) {
    return makeFileError(m_file, "the network cannot be run on this image: it is inconsistent (an index out of range)");
  }
  for (cv::Mat& m : outs)
    if (m.type() != CV_32F) return makeFileError(m_file, "the network's output is not 32-bit float");
  auto head = yoloHeadOf(outs, static_cast<int>(m_names.size()));
  if (!head) return head.error();
  m_head = *head;
  return decodeYolo(outs, static_cast<int>(m_names.size()), lb, bgr.cols, bgr.rows, m_decode);
}

}  // namespace ogsgg
