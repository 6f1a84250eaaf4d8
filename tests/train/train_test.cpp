// LibTorch twins vs the Eigen engine, the minibatch sampler, the ranking loss, and a short training run.

#include "core/train/trainer.h"
#include "core/train/checkpoint.h"

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <functional>
#include <limits>
#include <map>
#include <set>

#include <sys/stat.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/eval/evaluation.h"
#include "core/pipeline/dataset_filter.h"
#include "core/scene/formats/ogsgg_json.h"
#include "core/scene/image_files.h"
#include "core/synth/scene_generator.h"
#include "tests/support/test_files.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

ModelSpec spec(const std::string& arch) {
  ModelSpec s;
  s.architecture = arch;
  s.vectorDim = 20;
  s.hidden = arch == "simple-semantic" ? 64 : 48;
  s.predicates = {"a", "b", "c", "d", "e"};
  s.maskSize = 32;
  s.maskChannels = {8, 12, 6};
  s.maskDense = 16;
  s.semanticWidth = 24;
  s.stateSize = 20;
  return s;
}

FeatureMap randomFeatures(int channels, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 1);
  FeatureMap f;
  f.channels = channels;
  for (int i = 0; i < channels * kFeatureCells; ++i) f.data.push_back(u(rng));
  return f;
}

struct Inputs {
  std::vector<std::vector<float>> vectors;
  std::vector<Box> boxes;
};

Inputs randomInputs(int n, int dim, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  Inputs in;
  for (int i = 0; i < n; ++i) {
    std::vector<float> v(static_cast<size_t>(dim));
    for (float& x : v) x = g(rng);
    in.vectors.push_back(v);
    const double x = u(rng) * 500, y = u(rng) * 380;
    in.boxes.push_back({x, y, 10 + u(rng) * (630 - x), 10 + u(rng) * (470 - y)});
  }
  return in;
}

class Parity : public ::testing::TestWithParam<std::string> {};

TEST_P(Parity, EigenMatchesLibTorch) {
  for (unsigned seed : {1u, 2u}) {
    const SafeTensors w = randomWeights(spec(GetParam()), seed);
    auto model = SceneGraphModel::fromTensors(w, "random");
    ASSERT_TRUE(model) << model.error().what();
    const Inputs in = randomInputs(7, 20, seed + 10);
    const FeatureMap features = randomFeatures(model->spec().backbone.channels, seed + 20);
    const FeatureMap* f = model->spec().rans() ? &features : nullptr;
    const ScoreTable a = model->predict(in.vectors, in.boxes, 640, 480, f, {2, {}});
    const ScoreTable b = torchPredict(w, in.vectors, in.boxes, 640, 480, 1, f);
    ASSERT_EQ(a.data().size(), b.data().size());
    float worst = 0;
    for (size_t i = 0; i < a.data().size(); ++i) worst = std::max(worst, std::abs(a.data()[i] - b.data()[i]));
    std::printf("  %s seed %u: max |eigen - torch| = %g\n", GetParam().c_str(), seed, worst);
    EXPECT_LE(worst, 1e-4f);
  }
}

INSTANTIATE_TEST_SUITE_P(Architectures, Parity, ::testing::Values("simple-semantic", "simple-semantic-positional", "vrd-rans"),
                         [](const auto& info) {
                           return info.param == "simple-semantic" ? std::string("SimpleSemantic")
                                  : info.param == "vrd-rans"      ? std::string("VrdRans")
                                                                  : std::string("SemanticPositional");
                         });

// Writes the stored references tests/model/reference_test.cpp checks the Eigen engine against in a build
// without LibTorch: per architecture, random weights, random inputs and LibTorch's scores on them.
// Run by hand when an architecture changes: OGSGG_WRITE_MODEL_REFERENCE=tests/data/model build/.../test_train_train
TEST(Parity, WriteStoredReferences) {
  const char* dir = std::getenv("OGSGG_WRITE_MODEL_REFERENCE");
  if (!dir) GTEST_SKIP() << "set OGSGG_WRITE_MODEL_REFERENCE=DIR to write the stored references";
  std::filesystem::create_directories(dir);
  for (const std::string arch : {"simple-semantic", "simple-semantic-positional", "vrd-rans"}) {
    const SafeTensors w = randomWeights(spec(arch), 41);
    auto model = SceneGraphModel::fromTensors(w, "reference");
    ASSERT_TRUE(model) << model.error().what();
    const Inputs in = randomInputs(6, 20, 42);
    const FeatureMap features = randomFeatures(model->spec().backbone.channels, 43);
    const FeatureMap* f = model->spec().rans() ? &features : nullptr;
    const ScoreTable torch = torchPredict(w, in.vectors, in.boxes, 640, 480, 1, f);
    SafeTensors ref;
    ref.metadata["what"] = "inputs and LibTorch scores for " + arch + " (tests/train: Parity.WriteStoredReferences)";
    Tensor vectors{{in.vectors.size(), in.vectors[0].size()}, {}}, boxes{{in.boxes.size(), 4}, {}};
    for (const auto& v : in.vectors) vectors.data.insert(vectors.data.end(), v.begin(), v.end());
    for (const Box& b : in.boxes)
      for (double x : {b.x, b.y, b.w, b.h}) boxes.data.push_back(static_cast<float>(x));
    ref.tensors["vectors"] = vectors;
    ref.tensors["boxes"] = boxes;
    if (f) ref.tensors["features"] = Tensor{{static_cast<size_t>(f->channels), static_cast<size_t>(kFeatureCells)}, f->data};
    ref.tensors["scores"] = Tensor{{static_cast<size_t>(torch.rows()), static_cast<size_t>(torch.predicates())}, torch.data()};
    ASSERT_TRUE(w.write(std::string(dir) + "/" + arch + ".safetensors"));
    ASSERT_TRUE(ref.write(std::string(dir) + "/" + arch + "-reference.safetensors"));
  }
}

// The real parts together: a sample robot image through the builtin backbone into both engines.
TEST(Parity, VrdRansOnASampleImage) {
  const std::string json = test::repoPath("sample_data/teresa-like/teresa-like.json");
  auto ds = readOgsggJson(json, defaultNamesPath(json));
  ASSERT_TRUE(ds) << ds.error().what();
  const SceneGraph& g = ds->images.at(3);
  auto file = findImage(test::repoPath("sample_data/teresa-like/images"), g.id);
  ASSERT_TRUE(file) << file.error().what();
  auto features = builtinBackbone()->featuresOfFile(*file);
  ASSERT_TRUE(features) << features.error().what();
  ModelSpec s = ModelSpec::defaults("vrd-rans");  // the paper's widths, a CPU-sized mask branch
  s.vectorDim = 20;
  s.predicates = ds->predicates.names();
  s.maskSize = 32;
  s.maskChannels = {16, 24, 16};
  const SafeTensors w = randomWeights(s, 11);
  auto model = SceneGraphModel::fromTensors(w, "random");
  ASSERT_TRUE(model) << model.error().what();
  const Inputs in = randomInputs(static_cast<int>(g.objects.size()), 20, 12);
  std::vector<Box> boxes;
  for (const auto& o : g.objects) boxes.push_back(o.box);
  const ScoreTable a = model->predict(in.vectors, boxes, g.width, g.height, &*features);
  const ScoreTable b = torchPredict(w, in.vectors, boxes, g.width, g.height, 1, &*features);
  float worst = 0, range = 0;
  for (size_t i = 0; i < a.data().size(); ++i) {
    worst = std::max(worst, std::abs(a.data()[i] - b.data()[i]));
    range = std::max(range, std::abs(b.data()[i]));
  }
  std::printf("  vrd-rans, sample image %s (%zu objects): max |eigen - torch| = %g (scores up to %g)\n", g.id.c_str(), g.objects.size(), worst, range);
  EXPECT_GT(range, 1e-3f);
  EXPECT_LE(worst, 1e-4f);
}

TEST(Parity, EmbeddedModelOnASampleImage) {
  auto weights = SafeTensors::read(test::repoPath("resources/models/embedded.safetensors"));
  ASSERT_TRUE(weights) << weights.error().what();
  auto model = SceneGraphModel::fromTensors(*weights, "embedded");
  ASSERT_TRUE(model);
  auto vectors = SemanticVectors::load(test::repoPath("resources/vectors/wordnet-250.vec"));
  ASSERT_TRUE(vectors);
  const std::string json = test::repoPath("sample_data/teresa-like/teresa-like.json");
  auto ds = readOgsggJson(json, defaultNamesPath(json));
  ASSERT_TRUE(ds) << ds.error().what();
  const SceneGraph& g = ds->images.front();
  auto v = classVectors(g, ds->classes.names(), *vectors);
  ASSERT_TRUE(v);
  std::vector<Box> boxes;
  for (const auto& o : g.objects) boxes.push_back(o.box);
  const ScoreTable a = model->predict(*v, boxes, g.width, g.height), b = torchPredict(*weights, *v, boxes, g.width, g.height);
  float worst = 0;
  for (size_t i = 0; i < a.data().size(); ++i) worst = std::max(worst, std::abs(a.data()[i] - b.data()[i]));
  std::printf("  embedded model, sample image %s (%zu objects): max |eigen - torch| = %g\n", g.id.c_str(), g.objects.size(), worst);
  EXPECT_LE(worst, 1e-4f);
}

TEST(Weights, SafetensorsRoundTripAndHalf) {
  const SafeTensors w = randomWeights(spec("simple-semantic-positional"), 3);
  const std::string dir = test::scratchDir("weights");
  ASSERT_TRUE(w.write(dir + "/m.safetensors"));
  ASSERT_TRUE(w.write(dir + "/h.safetensors", true));
  auto full = SceneGraphModel::load(dir + "/m.safetensors");
  auto half = SceneGraphModel::load(dir + "/h.safetensors");
  ASSERT_TRUE(full && half);
  const Inputs in = randomInputs(4, 20, 9);
  const ScoreTable a = full->predict(in.vectors, in.boxes, 640, 480), b = half->predict(in.vectors, in.boxes, 640, 480);
  for (size_t i = 0; i < a.data().size(); ++i) EXPECT_NEAR(a.data()[i], b.data()[i], 5e-2);
}

TEST(Weights, BadFilesAreClearErrors) {
  const std::string dir = test::scratchDir("weights-bad");
  SafeTensors w = randomWeights(spec("simple-semantic"), 4);
  ASSERT_TRUE(w.write(dir + "/m.safetensors"));
  std::string bytes;
  {
    std::ifstream in(dir + "/m.safetensors", std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(dir + "/truncated.safetensors", std::ios::binary) << bytes.substr(0, bytes.size() - 100);
  auto t = SceneGraphModel::load(dir + "/truncated.safetensors");
  ASSERT_FALSE(t);
  EXPECT_THAT(t.error().what(), HasSubstr("lies outside the file (truncated?)"));
  // The header says semantic-positional, the tensors are simple-semantic.
  ModelSpec other = spec("simple-semantic-positional");
  w.metadata["ogsgg"] = other.toJson();
  ASSERT_TRUE(w.write(dir + "/mismatch.safetensors"));
  auto m = SceneGraphModel::load(dir + "/mismatch.safetensors");
  ASSERT_FALSE(m);
  EXPECT_THAT(m.error().what(), HasSubstr("has no tensor conv1.weight (another architecture?)"));
  w.metadata.clear();
  ASSERT_TRUE(w.write(dir + "/plain.safetensors"));
  EXPECT_THAT(SceneGraphModel::load(dir + "/plain.safetensors").error().message, HasSubstr("has no OG-SGG model header"));
}

TEST(Sampler, CountsFollowDesign) {
  auto image = [](int n, int positives) {
    SceneGraph g;
    g.objects.resize(static_cast<size_t>(n));
    for (int s = 0; s < n; ++s)
      for (int o = 0; o < n; ++o)
        if (s != o && static_cast<int>(g.triplets.size()) < positives) g.triplets.push_back({s, 0, o});
    return g;
  };
  auto count = [](const SceneGraph& g, const std::vector<int>& rows) {
    const int n = static_cast<int>(g.objects.size());
    std::set<int> pos;
    for (const Triplet& t : g.triplets) pos.insert(ScoreTable::rowOf(t.s, t.o, n));
    int p = 0;
    for (int r : rows) p += pos.count(r) > 0;
    return std::make_pair(p, static_cast<int>(std::set<int>(rows.begin(), rows.end()).size()));
  };
  // Many pairs and many positives: 16 positives, 16 negatives, no duplicates.
  const SceneGraph many = image(10, 40);
  auto rows = sampleMinibatch(many, 1);
  ASSERT_EQ(rows.size(), 32u);
  EXPECT_EQ(count(many, rows), std::make_pair(16, 32));
  // Few positives: all of them, the rest negatives.
  const SceneGraph few = image(10, 3);
  EXPECT_EQ(count(few, sampleMinibatch(few, 2)), std::make_pair(3, 32));
  // Few pairs (3 objects: 6 pairs): every pair once, then duplicates up to 32.
  const SceneGraph small = image(3, 2);
  rows = sampleMinibatch(small, 3);
  EXPECT_EQ(rows.size(), 32u);
  EXPECT_EQ(count(small, rows).second, 6);
  EXPECT_EQ(sampleMinibatch(small, 3), rows);  // seeded
}

TEST(RankingLoss, MatchesFiniteDifferences) {
  std::mt19937 rng(5);
  std::normal_distribution<float> g(0, 0.7f);
  const int pairs = 6, P = 4;
  std::vector<float> scores(pairs * P), targets(pairs * P, 0.f);
  for (float& s : scores) s = g(rng);
  for (int k : {1, 6, 11, 17}) targets[static_cast<size_t>(k)] = 1.f;
  std::vector<float> grad;
  const double base = rankingLoss(scores, targets, pairs, P, &grad);
  EXPECT_GT(base, 0);
  for (size_t i = 0; i < scores.size(); ++i) {
    const float h = 1e-3f;
    std::vector<float> up = scores, down = scores;
    up[i] += h;
    down[i] -= h;
    const double numeric = (rankingLoss(up, targets, pairs, P) - rankingLoss(down, targets, pairs, P)) / (2 * h);
    EXPECT_NEAR(grad[i], numeric, 1e-3) << "cell " << i;
  }
  // By hand: one positive at 1, one negative at 0.5: max(0, 1 - 0.5) over 2 cells.
  EXPECT_DOUBLE_EQ(rankingLoss({1.f, 0.5f}, {1.f, 0.f}, 1, 2), 0.25);
}

// A synthetic TERESA-like training set of `trainImages` and, for validation, the `valImages` the generator makes after them.
struct TrainVal {
  Dataset train, val;
};
TrainVal trainAndVal(unsigned seed, int trainImages, int valImages) {
  const synth::SceneGenerator gen(synth::Profile::TeresaLike, seed);
  TrainVal sets{gen.dataset(trainImages), gen.dataset(trainImages + valImages)};
  sets.val.images.erase(sets.val.images.begin(), sets.val.images.begin() + trainImages);
  return sets;
}

TEST(Training, CheckpointResumeAndLossCurve) {
  auto vectors = SemanticVectors::load(test::repoPath("resources/vectors/wordnet-250.vec"));
  ASSERT_TRUE(vectors);
  TrainVal sets = trainAndVal(5, 40, 10);
  Dataset &train = sets.train, &val = sets.val;
  const std::string dir = test::scratchDir("checkpoint");
  TrainOptions o;
  o.spec.hidden = 32;
  o.learningRate = 1e-3;
  o.patience = 10;
  o.checkpointDir = dir + "/ckpt";
  o.lossPng = dir + "/loss.png";
  o.epochs = 3;
  auto straight = trainModel(train, val, *vectors, o, [](const EpochReport& r) { std::printf("  straight epoch %d: %.6f %.6f\n", r.epoch, r.trainLoss, r.valLoss); });
  ASSERT_TRUE(straight) << straight.error().what();
  EXPECT_TRUE(std::filesystem::exists(dir + "/loss.png"));
  // Two epochs, then resume for the third: the same weights as three epochs in one go.
  o.checkpointDir = dir + "/ckpt2";
  o.epochs = 2;
  ASSERT_TRUE(trainModel(train, val, *vectors, o, [](const EpochReport& r) { std::printf("  first epoch %d: %.6f %.6f\n", r.epoch, r.trainLoss, r.valLoss); }));
  o.epochs = 3;
  o.resume = true;
  std::vector<int> seen;
  auto resumed = trainModel(train, val, *vectors, o, [&](const EpochReport& r) {
    std::printf("  resumed epoch %d: %.6f %.6f\n", r.epoch, r.trainLoss, r.valLoss);
    seen.push_back(r.epoch);
  });
  ASSERT_TRUE(resumed) << resumed.error().what();
  EXPECT_EQ(seen, std::vector<int>{3});
  const auto& a = straight->tensors.at("fc2.weight").data;
  const auto& b = resumed->tensors.at("fc2.weight").data;
  ASSERT_EQ(a.size(), b.size());
  double worst = 0;
  for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, static_cast<double>(std::abs(a[i] - b[i])));
  EXPECT_LT(worst, 1e-4);
  o.checkpointDir = dir + "/nothing-here";
  EXPECT_FALSE(trainModel(train, val, *vectors, o));
}

// Issue 28: a checkpoint is outside data, and so are the options: every bad one is an error naming what is
// wrong, never std::stoi's terminate, a LibTorch exception, a hang, or a run of the wrong length.
TEST(Training, HostileCheckpointsAndOptionsAreClearErrors) {
  auto vectors = SemanticVectors::load(test::repoPath("resources/vectors/wordnet-250.vec"));
  ASSERT_TRUE(vectors);
  TrainVal sets = trainAndVal(5, 12, 4);
  Dataset &train = sets.train, &val = sets.val;
  const std::string dir = test::scratchDir("hostile-checkpoint");
  TrainOptions o;
  o.spec.hidden = 16;
  o.learningRate = 1e-3;
  o.patience = 5;
  o.epochs = 1;
  o.checkpointDir = dir + "/good";
  auto first = trainModel(train, val, *vectors, o);
  ASSERT_TRUE(first) << first.error().what();
  auto good = SafeTensors::read(dir + "/good/last.safetensors");
  ASSERT_TRUE(good) << good.error().what();
  o.epochs = 2;
  o.resume = true;
  auto expectRefused = [&](const std::string& name, const std::function<void(SafeTensors&)>& spoil, const std::string& expected) {
    namespace fs = std::filesystem;
    const std::string ckpt = dir + "/" + name;
    fs::create_directories(ckpt);
    for (const char* f : {"best.safetensors", "optimizer.pt"}) fs::copy_file(dir + "/good/" + f, ckpt + "/" + f, fs::copy_options::overwrite_existing);
    SafeTensors last = *good;
    spoil(last);
    ASSERT_TRUE(last.write(ckpt + "/last.safetensors"));
    TrainOptions bad = o;
    bad.checkpointDir = ckpt;
    auto r = trainModel(train, val, *vectors, bad);
    ASSERT_FALSE(r) << name;
    EXPECT_THAT(r.error().what(), HasSubstr(expected)) << name;
  };
  expectRefused("no-epoch", [](SafeTensors& t) { t.metadata.erase("epoch"); }, "has no \"epoch\" in its metadata");
  expectRefused("text-epoch", [](SafeTensors& t) { t.metadata["epoch"] = "one"; }, "metadata \"epoch\" is \"one\", not a whole number");
  expectRefused("empty-epoch", [](SafeTensors& t) { t.metadata["epoch"] = ""; }, "not a whole number");
  expectRefused("real-epoch", [](SafeTensors& t) { t.metadata["epoch"] = "1.5"; }, "not a whole number");
  expectRefused("huge-epoch", [](SafeTensors& t) { t.metadata["epoch"] = "2147483647"; }, "at epoch 2147483647, but --epochs is 2");
  expectRefused("negative-epoch", [](SafeTensors& t) { t.metadata["epoch"] = "-100"; }, "at epoch -100, but --epochs is 2");
  expectRefused("text-since", [](SafeTensors& t) { t.metadata["since_best"] = "x"; }, "metadata \"since_best\" is \"x\"");
  expectRefused("nan-loss", [](SafeTensors& t) { t.metadata["best_loss"] = "nan"; }, "not a finite loss");
  expectRefused("minus-inf-loss", [](SafeTensors& t) { t.metadata["best_loss"] = "-inf"; }, "not a finite loss");
  expectRefused("reshaped", [](SafeTensors& t) {
    auto& w = t.tensors.at("fc2.weight");
    w.shape = {w.data.size(), 1};
  }, "tensor fc2.weight has shape");
  // optimizer.pt a FIFO: refused at once (LibTorch would wait for a writer forever).
  {
    namespace fs = std::filesystem;
    const std::string ckpt = dir + "/fifo";
    fs::create_directories(ckpt);
    for (const char* f : {"best.safetensors", "last.safetensors"}) fs::copy_file(dir + "/good/" + f, ckpt + "/" + f, fs::copy_options::overwrite_existing);
    ASSERT_EQ(::mkfifo((ckpt + "/optimizer.pt").c_str(), 0600), 0);
    TrainOptions bad = o;
    bad.checkpointDir = ckpt;
    auto r = trainModel(train, val, *vectors, bad);
    ASSERT_FALSE(r);
    EXPECT_THAT(r.error().what(), HasSubstr("optimizer.pt"));
  }
  // The options.
  auto refusedOption = [&](const std::function<void(TrainOptions&)>& set, const std::string& expected) {
    TrainOptions bad;
    bad.spec.hidden = 16;
    bad.epochs = 1;
    set(bad);
    auto r = trainModel(train, val, *vectors, bad);
    ASSERT_FALSE(r) << expected;
    EXPECT_THAT(r.error().what(), HasSubstr(expected));
  };
  refusedOption([](TrainOptions& t) { t.learningRate = std::numeric_limits<double>::infinity(); }, "lr must be above 0 and at most 1");
  refusedOption([](TrainOptions& t) { t.learningRate = 1e30; }, "lr must be above 0 and at most 1");
  refusedOption([](TrainOptions& t) { t.weightDecay = std::nan(""); }, "wd must be from 0 to 1");
  refusedOption([](TrainOptions& t) { t.threads = 100000; }, "threads must be from 0 (automatic) to");
  refusedOption([](TrainOptions& t) { t.spec.hidden = 1000000000; }, "hidden must be at most 65536");
  refusedOption([&](TrainOptions& t) { t.lossCsv = dir + "/no/such/folder/loss.csv"; }, "loss.csv: cannot be written");
  // Every write of the trainer is checked: a checkpoint folder that is a file stops the run with its name.
  test::writeBytes(dir + "/a-file", "x");
  refusedOption([&](TrainOptions& t) { t.checkpointDir = dir + "/a-file"; }, "a-file: cannot be made for the checkpoint");
}

// The checkpoint's state, written and read back as the trainer does (torch-free: core/train/checkpoint).
TEST(Training, CheckpointStateRoundTrips) {
  const std::string dir = test::scratchDir("checkpoint-state") + "/ckpt";
  Checkpoint c;
  c.last.tensors["w"] = {{2}, {1.f, 2.f}};
  c.best.tensors["w"] = {{2}, {3.f, 4.f}};
  c.epoch = 3;
  c.bestLoss = 0.25;
  c.sinceBest = 1;
  c.history = {{1, 0.9, 0.8}, {2, 0.7, 0.25}, {3, 0.6, 0.3}};
  ASSERT_TRUE(c.write(dir));
  auto back = Checkpoint::read(dir, 5, 2);
  ASSERT_TRUE(back) << back.error().what();
  EXPECT_EQ(back->epoch, 3);
  EXPECT_DOUBLE_EQ(back->bestLoss, 0.25);
  EXPECT_EQ(back->sinceBest, 1);
  ASSERT_EQ(back->history.size(), 3u);
  EXPECT_DOUBLE_EQ(back->history[1].valLoss, 0.25);
  EXPECT_EQ(back->best.tensors.at("w").data, (std::vector<float>{3.f, 4.f}));
  // Read for a shorter run or a smaller patience: named, not trained on.
  auto done = Checkpoint::read(dir, 2, 2);
  ASSERT_FALSE(done);
  EXPECT_THAT(done.error().what(), HasSubstr("at epoch 3, but --epochs is 2"));
  auto impatient = Checkpoint::read(dir, 5, 0);
  ASSERT_FALSE(impatient);
  EXPECT_THAT(impatient.error().what(), HasSubstr("metadata \"since_best\" is 1, out of range (0 to 0)"));
  EXPECT_EQ(lossCsv(c.history).substr(0, 32), "epoch,train_loss,val_loss\n1,0.9,");
}

// What early stopping promises (issue 28: the test that stood here compared the minimum of a list with one of
// its members): the weights returned are those of the epoch with the lowest validation loss, not the last
// epoch's, and training stops once `patience` epochs in a row bring no improvement. Each epoch's weights are
// caught from the checkpoint (written after the progress call, so epoch e's call sees epoch e − 1's).
TEST(Training, EarlyStoppingReturnsTheBestEpochsWeights) {
  auto vectors = SemanticVectors::load(test::repoPath("resources/vectors/wordnet-250.vec"));
  ASSERT_TRUE(vectors);
  TrainVal sets = trainAndVal(9, 20, 6);
  Dataset &train = sets.train, &val = sets.val;
  bool stoppedEarly = false;
  // Large rates: the validation loss goes up and down, so both stopping and restoring happen.
  for (const auto& [rate, patience] : {std::pair{0.05, 2}, std::pair{0.3, 1}, std::pair{0.6, 1}}) {
    const std::string dir = test::scratchDir("early-stopping-" + std::to_string(patience) + "-" + std::to_string(static_cast<int>(rate * 100)));
    TrainOptions o;
    o.spec.hidden = 16;
    o.learningRate = rate;
    o.patience = patience;
    o.epochs = 12;
    o.checkpointDir = dir;
    std::vector<EpochReport> epochs;
    std::map<int, std::vector<float>> weightsOf;  // epoch -> fc2.weight
    auto r = trainModel(train, val, *vectors, o, [&](const EpochReport& e) {
      epochs.push_back(e);
      if (e.epoch > 1)
        if (auto last = SafeTensors::read(dir + "/last.safetensors")) weightsOf[e.epoch - 1] = last->tensors.at("fc2.weight").data;
    });
    ASSERT_TRUE(r) << r.error().what();
    auto last = SafeTensors::read(dir + "/last.safetensors");
    ASSERT_TRUE(last);
    weightsOf[epochs.back().epoch] = last->tensors.at("fc2.weight").data;
    const auto best = std::min_element(epochs.begin(), epochs.end(), [](const EpochReport& a, const EpochReport& b) { return a.valLoss < b.valLoss; });
    std::printf("  lr %.2f, patience %d: %zu epochs, the best %d\n", rate, patience, epochs.size(), best->epoch);
    EXPECT_EQ(r->tensors.at("fc2.weight").data, weightsOf.at(best->epoch)) << "best epoch " << best->epoch;
    // Stopped exactly `patience` epochs after the best one, or ran them all.
    if (static_cast<int>(epochs.size()) < o.epochs) {
      stoppedEarly = true;
      EXPECT_EQ(epochs.back().epoch, best->epoch + o.patience);
      EXPECT_NE(r->tensors.at("fc2.weight").data, weightsOf.at(epochs.back().epoch));  // not the last epoch's
    } else {
      EXPECT_GE(best->epoch, o.epochs - o.patience + 1);
    }
  }
  EXPECT_TRUE(stoppedEarly);  // (else the stopping rule went untested)
}

TEST(Training, ACancelStopsWithACancelledError) {
  auto vectors = SemanticVectors::load(test::repoPath("resources/vectors/wordnet-250.vec"));
  ASSERT_TRUE(vectors);
  const synth::SceneGenerator gen(synth::Profile::TeresaLike, 5);
  Dataset train = gen.dataset(40), val = gen.dataset(10);
  TrainOptions o;
  o.spec.hidden = 32;
  o.epochs = 50;
  o.patience = 50;
  int polls = 0, epochs = 0;
  o.cancelled = [&] { return ++polls > 60; };  // one and a half epochs of 40 minibatches
  auto r = trainModel(train, val, *vectors, o, [&](const EpochReport&) { ++epochs; });
  ASSERT_FALSE(r);
  EXPECT_TRUE(r.error().cancelled);
  EXPECT_EQ(r.error().what(), "training cancelled");
  EXPECT_EQ(epochs, 1);
  EXPECT_EQ(polls, 61);
}

TEST(Training, ShortRunLearnsSomething) {
  auto onto = Ontology::load(test::repoPath("ontologies/teresa.owl"));
  ASSERT_TRUE(onto);
  auto vectors = SemanticVectors::load(test::repoPath("resources/vectors/wordnet-250.vec"));
  ASSERT_TRUE(vectors);
  // Robot-profile scenes (already in ontology predicates) for training, validation and test.
  const synth::SceneGenerator gen(synth::Profile::TeresaLike, 77);
  Dataset all = gen.dataset(420);
  Dataset train = all, val = all, test = all;
  train.images.assign(all.images.begin(), all.images.begin() + 300);
  val.images.assign(all.images.begin() + 300, all.images.begin() + 360);
  test.images.assign(all.images.begin() + 360, all.images.end());
  TrainOptions o;
  o.spec.architecture = "simple-semantic";
  o.epochs = 6;
  o.learningRate = 1e-3;
  std::vector<EpochReport> epochs;
  auto w = trainModel(train, val, *vectors, o, [&](const EpochReport& r) {
    std::printf("  epoch %d: train %.4f, val %.4f, %.0f images/s\n", r.epoch, r.trainLoss, r.valLoss, r.imagesPerSecond);
    epochs.push_back(r);
  });
  ASSERT_TRUE(w) << w.error().what();
  ASSERT_GE(epochs.size(), 2u);
  EXPECT_LT(epochs.back().trainLoss, epochs.front().trainLoss);
  auto model = SceneGraphModel::fromTensors(*w, "trained");
  ASSERT_TRUE(model);
  // R@20 (k = 1, no post-processing) of the model vs a seeded random scorer on the held-out scenes.
  ScoreSet trained, random;
  std::mt19937 rng(1);
  std::normal_distribution<float> noise(0, 1);
  for (const SceneGraph& g : test.images) {
    auto v = classVectors(g, test.classes.names(), *vectors);
    ASSERT_TRUE(v);
    std::vector<Box> boxes;
    for (const auto& ob : g.objects) boxes.push_back(ob.box);
    trained.images[g.id] = model->predict(*v, boxes, g.width, g.height);
    ScoreTable r(static_cast<int>(g.objects.size()), test.predicates.size());
    for (float& x : r.data()) x = noise(rng);
    random.images[g.id] = r;
  }
  EvaluationOptions eo;
  eo.levels = {PostLevel::None};
  eo.Ks = {20};
  eo.ks = {1};
  const SceneBinding b = SceneBinding::bind(*onto, test.classes, test.predicates);
  EvaluationReport rt, rr;
  ASSERT_TRUE(evaluate(test, trained, *onto, b, nullptr, eo, "trained", rt));
  ASSERT_TRUE(evaluate(test, random, *onto, b, nullptr, eo, "random", rr));
  const double r20 = rt.rows[0].values[1][20].recall, rand20 = rr.rows[0].values[1][20].recall;
  std::printf("  R@20 (k=1): trained %.3f, random %.3f\n", r20, rand20);
  EXPECT_GT(r20, rand20 + 0.15);
}

}  // namespace
}  // namespace ogsgg
