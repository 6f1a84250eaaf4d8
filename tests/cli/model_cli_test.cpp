// `ogsgg train`, `predict` and `evaluate --model` as a user runs them, on small synthetic sets.

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/scores/score_table.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;
using test::CliRun;
using test::ogsgg;

const std::string kTeresa = test::repoPath("ontologies/teresa.owl");

TEST(ModelCli, TrainPredictEvaluate) {
  const std::string dir = test::scratchDir("cli-model");
  ASSERT_EQ(ogsgg("synth --profile teresa-like --images 60 --seed 3 --out " + dir + "/train").code, 0);
  ASSERT_EQ(ogsgg("synth --profile teresa-like --images 20 --seed 4 --out " + dir + "/val").code, 0);
  CliRun r = ogsgg("train --arch simple-semantic --train " + dir + "/train/teresa-like.json --val " + dir +
                   "/val/teresa-like.json --epochs 2 --lr 1e-3 --hidden 64 --loss-csv " + dir + "/loss.csv -o " + dir + "/m.safetensors");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("epoch 1/2"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/loss.csv"));
  r = ogsgg("predict --model " + dir + "/m.safetensors --test " + dir + "/val/teresa-like.json -o " + dir + "/scores.zip");
  ASSERT_EQ(r.code, 0) << r.out;
  auto scores = readScores(dir + "/scores.zip");
  ASSERT_TRUE(scores);
  EXPECT_EQ(scores->images.size(), 20u);
  r = ogsgg("evaluate --ontology " + kTeresa + " --test " + dir + "/val/teresa-like.json --model " + dir + "/m.safetensors --post none,axioms");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, ::testing::ContainsRegex("m +axioms"));
}

// VRD-RANS looks at the images: rendered by synth, found in images/ beside each dataset, read through the
// builtin backbone; a file that is not an image stops predict with its name.
TEST(ModelCli, VrdRansOnRenderedImages) {
  const std::string dir = test::scratchDir("cli-rans");
  ASSERT_EQ(ogsgg("synth --profile teresa-like --images 16 --seed 5 --render --out " + dir + "/train").code, 0);
  ASSERT_EQ(ogsgg("synth --profile teresa-like --images 6 --seed 6 --render --out " + dir + "/val").code, 0);
  CliRun r = ogsgg("train --arch vrd-rans --train " + dir + "/train/teresa-like.json --val " + dir + "/val/teresa-like.json --epochs 1 " +
                   "--lr 1e-3 --hidden 64 --semantic-width 32 --state-size 32 --mask-size 32 --mask-channels 8,8,8 --mask-dense 32 -o " + dir +
                   "/rans.safetensors");
  ASSERT_EQ(r.code, 0) << r.out;
  r = ogsgg("predict --model " + dir + "/rans.safetensors --test " + dir + "/val/teresa-like.json -o " + dir + "/scores.zip");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("(vrd-rans)"));
  auto scores = readScores(dir + "/scores.zip");
  ASSERT_TRUE(scores);
  EXPECT_EQ(scores->images.size(), 6u);
  std::filesystem::create_directories(dir + "/broken");
  for (const auto& e : std::filesystem::directory_iterator(dir + "/val/images")) std::filesystem::copy(e.path(), dir + "/broken");
  std::ofstream(dir + "/broken/3.png") << "not a png";
  r = ogsgg("predict --model " + dir + "/rans.safetensors --test " + dir + "/val/teresa-like.json --images " + dir + "/broken -o " + dir + "/s.zip");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("broken/3.png: cannot be read as an image"));
  r = ogsgg("predict --model " + dir + "/rans.safetensors --test " + dir + "/val/teresa-like.json --images " + dir + " -o " + dir + "/s.zip");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("has no image file for image"));
}

TEST(ModelCli, Errors) {
  const std::string dir = test::scratchDir("cli-model-bad");
  std::ofstream(dir + "/bad.safetensors") << "nonsense";
  CliRun r = ogsgg("predict --model " + dir + "/bad.safetensors --test " + test::repoPath("sample_data/teresa-like/teresa-like.json") + " -o x.zip");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("bad.safetensors: is truncated"));
  // A vector file without the test set's classes is named, with the classes it lacks.
  ASSERT_EQ(ogsgg("synth --profile teresa-like --images 20 --seed 4 --out " + dir + "/set").code, 0);
  ASSERT_EQ(ogsgg("train --arch simple-semantic --train " + dir + "/set/teresa-like.json --val " + dir +
                  "/set/teresa-like.json --epochs 1 --hidden 16 -o " + dir + "/m.safetensors").code, 0);
  std::string line = "zebra";
  for (int i = 0; i < 250; ++i) line += " 0.1";
  std::ofstream(dir + "/tiny.vec") << "1 250\n" << line << "\n";
  r = ogsgg("predict --model " + dir + "/m.safetensors --vectors " + dir + "/tiny.vec --test " + dir + "/set/teresa-like.json -o " + dir + "/s.zip");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("the word vectors have no vector for the class(es)"));
}

}  // namespace
}  // namespace ogsgg
