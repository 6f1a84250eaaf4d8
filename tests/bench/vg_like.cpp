#include "tests/bench/vg_like.h"

#include <random>

namespace ogsgg::bench {
namespace {

// VG-SGG's vocabularies (Xu et al. 2017), most frequent predicates first.
const char* const kClasses[] = {
    "airplane", "animal", "arm", "bag", "banana", "basket", "beach", "bear", "bed", "bench", "bike", "bird", "board", "boat", "book",
    "boot", "bottle", "bowl", "box", "boy", "branch", "building", "bus", "cabinet", "cap", "car", "cat", "chair", "child", "clock",
    "coat", "counter", "cow", "cup", "curtain", "desk", "dog", "door", "drawer", "ear", "elephant", "engine", "eye", "face", "fence",
    "finger", "flag", "flower", "food", "fork", "fruit", "giraffe", "girl", "glass", "glove", "guy", "hair", "hand", "handle", "hat",
    "head", "helmet", "hill", "horse", "house", "jacket", "jean", "kid", "kite", "lady", "lamp", "laptop", "leaf", "leg", "letter",
    "light", "logo", "man", "men", "motorcycle", "mountain", "mouth", "neck", "nose", "number", "orange", "pant", "paper", "paw",
    "people", "person", "phone", "pillow", "pizza", "plane", "plant", "plate", "player", "pole", "post", "pot", "racket", "railing",
    "rock", "roof", "room", "screen", "seat", "sheep", "shelf", "shirt", "shoe", "short", "sidewalk", "sign", "sink", "skateboard",
    "ski", "skier", "sneaker", "snow", "sock", "stand", "street", "surfboard", "table", "tail", "tie", "tile", "tire", "toilet",
    "towel", "tower", "track", "train", "tree", "truck", "trunk", "umbrella", "vase", "vegetable", "vehicle", "wave", "wheel",
    "window", "windshield", "wing", "wire", "woman", "zebra"};
const char* const kPredicates[] = {
    "on", "has", "wearing", "of", "in", "near", "behind", "with", "holding", "above", "sitting on", "wears", "under", "riding",
    "in front of", "standing on", "at", "carrying", "attached to", "walking on", "over", "for", "looking at", "watching",
    "hanging from", "laying on", "eating", "and", "belonging to", "parked on", "using", "covering", "between", "along", "covered in",
    "part of", "lying on", "on back of", "to", "walking in", "mounted on", "across", "against", "from", "growing on", "painted on",
    "playing", "made of", "says", "flying in"};

}  // namespace

Dataset vgLikeDataset(size_t images, unsigned seed) {
  std::mt19937 rng(seed);
  Dataset ds;
  for (const char* c : kClasses) ds.classes.add(c);
  for (const char* p : kPredicates) ds.predicates.add(p);
  std::vector<double> classWeights, predWeights;
  for (int i = 0; i < ds.classes.size(); ++i) classWeights.push_back(1.0 / (1 + (i * 37) % ds.classes.size()));
  for (int i = 0; i < ds.predicates.size(); ++i) predWeights.push_back(1.0 / ((i + 1) * (i + 1) * 0.3 + 1));
  std::discrete_distribution<int> cls(classWeights.begin(), classWeights.end()), pred(predWeights.begin(), predWeights.end());
  std::uniform_int_distribution<int> objects(6, 16), coord(0, 500), size(10, 300);
  std::poisson_distribution<int> triplets(5.5);
  ds.images.reserve(images);
  for (size_t i = 0; i < images; ++i) {
    SceneGraph g;
    g.id = std::to_string(i + 1);
    g.width = 800;
    g.height = 600;
    const int n = objects(rng);
    for (int k = 0; k < n; ++k) g.objects.push_back({cls(rng), {double(coord(rng)), double(coord(rng) % 300), double(size(rng)), double(size(rng))}});
    std::uniform_int_distribution<int> obj(0, n - 1);
    const int t = std::max(1, triplets(rng));
    for (int k = 0; k < t; ++k) {
      const int s = obj(rng), o = obj(rng);
      if (s != o) g.addTriplet({s, pred(rng), o});
    }
    ds.images.push_back(std::move(g));
  }
  return ds;
}

}  // namespace ogsgg::bench
