#include "tests/support/darknet_writer.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>

namespace ogsgg::test {

std::string DarknetYolo::cfg() const {
  const int filters = 3 * (5 + classes);
  std::string anchorText;
  for (size_t i = 0; i < anchors.size(); ++i) anchorText += (i ? "," : "") + std::to_string(anchors[i]);
  return "[net]\nwidth=" + std::to_string(side) + "\nheight=" + std::to_string(side) + "\nchannels=3\n\n[maxpool]\nsize=" + std::to_string(side / 4) +
         "\nstride=" + std::to_string(side / 4) +
         (batchNorm ? "\n\n[convolutional]\nbatch_normalize=1\nfilters=4\nsize=1\nstride=1\npad=0\nactivation=leaky" : "") +
         "\n\n[convolutional]\nfilters=" + std::to_string(filters) +
         "\nsize=1\nstride=1\npad=0\nactivation=linear\n\n[yolo]\nmask=0,1,2\nanchors=" + anchorText + "\nclasses=" + std::to_string(classes) +
         "\nnum=3\n";
}

std::string DarknetYolo::weights() const {
  const int filters = 3 * (5 + classes);
  std::string out;
  const int32_t header[3] = {0, 2, 0};
  const uint64_t seen = 0;
  out.append(reinterpret_cast<const char*>(header), sizeof header);
  out.append(reinterpret_cast<const char*>(&seen), sizeof seen);
  auto floats = [&out](const std::vector<float>& v) { out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(float)); };
  if (batchNorm) {
    floats(std::vector<float>(4, 0.0f));  // biases (the normalisation's shift)
    floats(std::vector<float>(4, 1.0f));  // scales
    floats(std::vector<float>(4, 0.0f));  // rolling mean
    floats(std::vector<float>(4, 1.0f));  // rolling variance
    floats(std::vector<float>(4 * 3, 0.0f));
  }
  std::vector<float> b = biases;
  b.resize(static_cast<size_t>(filters), 0.0f);
  out.append(reinterpret_cast<const char*>(b.data()), b.size() * sizeof(float));
  const std::vector<float> w(static_cast<size_t>(filters * (batchNorm ? 4 : 3)), 0.0f);
  out.append(reinterpret_cast<const char*>(w.data()), w.size() * sizeof(float));
  return out;
}

void writeDarknetBackbone(const std::string& dir, int classes, float objectnessLogit) {
  struct Conv {
    int filters;
    bool pool;
  };
  const std::vector<Conv> layers{{16, true}, {32, true}, {64, true}, {128, true}, {256, true}, {512, false}, {256, false}};
  std::string cfg = "[net]\nwidth=416\nheight=416\nchannels=3\n\n";
  std::vector<float> params;
  std::mt19937 rng(7);
  std::normal_distribution<float> weight(0.0f, 0.05f);
  int channels = 3;
  for (const Conv& c : layers) {
    cfg += "[convolutional]\nbatch_normalize=1\nfilters=" + std::to_string(c.filters) + "\nsize=3\nstride=1\npad=1\nactivation=leaky\n\n";
    for (float v : {0.0f, 1.0f, 0.0f, 1.0f})  // biases, scales, rolling mean, rolling variance
      params.insert(params.end(), static_cast<size_t>(c.filters), v);
    for (int k = 0; k < c.filters * channels * 9; ++k) params.push_back(weight(rng));
    channels = c.filters;
    if (c.pool) cfg += "[maxpool]\nsize=2\nstride=2\n\n";
  }
  const int head = 3 * (5 + classes);
  cfg += "[convolutional]\nfilters=" + std::to_string(head) + "\nsize=1\nstride=1\npad=0\nactivation=linear\n\n";
  for (int a = 0; a < 3; ++a) {  // per anchor: box offsets 0, the objectness bias, every class σ(−0.5)
    params.insert(params.end(), 4, 0.0f);
    params.push_back(objectnessLogit);
    params.insert(params.end(), static_cast<size_t>(classes), -0.5f);
  }
  for (int k = 0; k < head * channels; ++k) params.push_back(weight(rng));
  cfg += "[yolo]\nmask=0,1,2\nanchors=81,82, 135,169, 344,319\nclasses=" + std::to_string(classes) + "\nnum=3\n";
  writeFile(dir + "/bench.cfg", cfg);
  std::string w;
  const int32_t header[3] = {0, 2, 0};
  const uint64_t seen = 0;
  w.append(reinterpret_cast<const char*>(header), sizeof header);
  w.append(reinterpret_cast<const char*>(&seen), sizeof seen);
  w.append(reinterpret_cast<const char*>(params.data()), params.size() * sizeof(float));
  writeFile(dir + "/bench.weights", w);
  std::string names;
  for (int c = 0; c < classes; ++c) names += "class" + std::to_string(c) + "\n";
  writeFile(dir + "/bench.names", names);
}

void writeFile(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace ogsgg::test
