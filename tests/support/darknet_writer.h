#pragma once
// A small Darknet YOLO network written by the tests (no downloaded weights): [net] → [maxpool] to a 4 × 4 grid →
// a 1 × 1 [convolutional] with zero weights (its biases decide every cell's output) → [yolo] with three anchors.

#include <string>
#include <vector>

namespace ogsgg::test {

struct DarknetYolo {
  int side = 32;                // network input
  int classes = 1;
  std::vector<int> anchors{8, 8, 10, 10, 24, 24};  // pixels, three (w, h)
  std::vector<float> biases;    // 3 · (5 + classes): per anchor tx, ty, tw, th, objectness, class logits
  bool batchNorm = false;       // a 4-filter batch-normalised 1 × 1 convolution first (zero weights, unit scale)
  std::string cfg() const;
  /** The .weights bytes: header (0.2.0, seen), then biases and weights of the one convolution. */
  std::string weights() const;
};

void writeFile(const std::string& path, const std::string& bytes);

/** A detector of realistic cost, ~11 MB: a YOLOv3-tiny-like backbone (seven batch-normalised 3 × 3 convolutions,
 *  16 … 512 filters, five max pools), 416 × 416 input, a [yolo] head; seeded random weights. Writes
 *  dir/bench.cfg, bench.weights and bench.names (`classes` names). The head's objectness bias decides how many of
 *  the 507 cells propose a box: 2 (σ = 0.88, with every class at σ(−0.5)) makes nearly all of them pass 0.25. */
void writeDarknetBackbone(const std::string& dir, int classes, float objectnessLogit = 2.0f);

}  // namespace ogsgg::test
