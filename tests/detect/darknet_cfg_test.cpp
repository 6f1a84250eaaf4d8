// Darknet .cfg files that crashed OpenCV's importer (issue 28): each is refused by our check first, with the
// file, the line and what is wrong; and the networks the tests write, and the real ones' layouts, pass.

#include "core/detect/darknet_cfg.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/detect/dnn_detector.h"
#include "core/util/text.h"
#include "tests/support/darknet_writer.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

struct BadCfg {
  const char* name;
  std::string cfg;
  const char* expected;
};
void PrintTo(const BadCfg& c, std::ostream* os) { *os << c.name; }

// The tests' tiny YOLO with one line replaced (or added after the given one).
std::string tinyWith(const std::string& from, const std::string& to) {
  std::string cfg = test::DarknetYolo().cfg();
  const size_t at = cfg.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return cfg.replace(at, from.size(), to);
}

class DarknetCfgBad : public ::testing::TestWithParam<BadCfg> {};

TEST_P(DarknetCfgBad, RefusedBeforeOpenCvSeesIt) {
  const BadCfg& c = GetParam();
  const Status st = checkDarknetCfg("net.cfg", c.cfg);
  ASSERT_FALSE(st) << c.name;
  EXPECT_THAT(st.error().what(), HasSubstr(c.expected));
  // Through the detector as `ogsgg detect` and the studio load it: the same error, no crash.
  const std::string dir = test::scratchDir(std::string("darknet-bad-") + c.name);
  test::DarknetYolo net;
  test::writeFile(dir + "/net.cfg", c.cfg);
  test::writeFile(dir + "/net.weights", net.weights());
  test::writeFile(dir + "/net.names", "person\n");
  DetectorOptions o;
  o.model = dir + "/net.cfg";
  o.weights = dir + "/net.weights";
  o.names = dir + "/net.names";
  auto d = DnnDetector::load(o);
  ASSERT_FALSE(d);
  EXPECT_THAT(d.error().what(), HasSubstr(dir + "/net.cfg:"));
  EXPECT_THAT(d.error().what(), HasSubstr(c.expected));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, DarknetCfgBad,
    ::testing::Values(
        BadCfg{"GroupsZero", tinyWith("filters=18\n", "filters=18\ngroups=0\n"), "groups=0: must be from 1 to 32768"},
        BadCfg{"GroupsText", tinyWith("filters=18\n", "filters=18\ngroups=abc\n"), "groups=abc: not a whole number"},
        BadCfg{"GroupsNotDividing", tinyWith("filters=18\n", "filters=18\ngroups=4\n"), "groups=4: does not divide filters=18"},
        BadCfg{"GroupsNotDividingInput", tinyWith("filters=18\n", "filters=18\ngroups=2\n"), "groups=2: does not divide the 3 input channels"},
        BadCfg{"MaskHuge", tinyWith("mask=0,1,2", "mask=0,1,100000"), "mask: anchor 100000 does not exist (anchors= gives 3"},
        BadCfg{"MaskPastAnchors", tinyWith("mask=0,1,2", "mask=0,1,3"), "mask: anchor 3 does not exist"},
        BadCfg{"MaskNegative", tinyWith("mask=0,1,2", "mask=-5"), "mask: anchor -5 does not exist"},
        BadCfg{"MaskText", tinyWith("mask=0,1,2", "mask=0,one"), "\"one\" is not a whole number"},
        BadCfg{"NumNotAnchors", tinyWith("num=3", "num=9"), "num=9, but anchors= gives 3"},
        BadCfg{"RouteMinInt", tinyWith("[yolo]", "[route]\nlayers=-2147483648\n\n[yolo]"), "layers=-2147483648: names no earlier layer"},
        BadCfg{"RouteHuge", tinyWith("[yolo]", "[route]\nlayers=7\n\n[yolo]"), "layers=7: names no earlier layer (there are 2 before this one)"},
        BadCfg{"RouteItself", tinyWith("[yolo]", "[route]\nlayers=0,2\n\n[yolo]"), "layers=2: names no earlier layer"},
        BadCfg{"ShortcutPast", tinyWith("[yolo]", "[shortcut]\nfrom=-3\n\n[yolo]"), "from=-3: names no earlier layer"},
        BadCfg{"WidthText", tinyWith("width=32", "width=wide"), "width=wide: not a whole number"},
        BadCfg{"FiltersHuge", tinyWith("filters=18", "filters=1000000000"), "filters=1000000000: must be from 1 to 32768"},
        BadCfg{"StrideZero", tinyWith("stride=8", "stride=0"), "[maxpool] (layer 0) stride=0: must be from 1 to 64"},
        BadCfg{"SecondNet", tinyWith("[yolo]", "[net]\nwidth=32\n\n[yolo]"), "a second [net]"},
        BadCfg{"NetNotFirst", "[convolutional]\nfilters=18\n\n[net]\nwidth=32\n", "the first section must be [net]"},
        BadCfg{"KeyBeforeSection", "width=32\n[net]\n", "key=value before the first section"},
        BadCfg{"OddAnchors", tinyWith("num=3", "num=3\nanchors=1,2,3"), "anchors: 3 numbers, not (width, height) pairs"},
        BadCfg{"BrokenSection", tinyWith("[maxpool]", "[maxpool"), "\"[maxpool\" is not a [section] line"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(DarknetCfg, TheTestsNetworksAndRealLayoutsPass) {
  EXPECT_TRUE(checkDarknetCfg("tiny.cfg", test::DarknetYolo().cfg()));
  const std::string dir = test::scratchDir("darknet-cfg-backbone");
  test::writeDarknetBackbone(dir, 80, 0.0f);
  std::string backbone;
  ASSERT_TRUE(readFile(dir + "/bench.cfg", backbone));
  const Status st = checkDarknetCfg("bench.cfg", backbone);
  EXPECT_TRUE(st) << (st ? "" : st.error().what());
  // YOLOv4-tiny's shape: grouped routes, a shortcut, two heads, upsampling, negative and absolute indices.
  const std::string v4tiny =
      "[net]\nwidth=416\nheight=416\nchannels=3\n\n"
      "[convolutional]\nbatch_normalize=1\nfilters=32\nsize=3\nstride=2\npad=1\nactivation=leaky\n\n"
      "[convolutional]\nbatch_normalize=1\nfilters=64\nsize=3\nstride=2\npad=1\nactivation=leaky\n\n"
      "[route]\nlayers=-1\ngroups=2\ngroup_id=1\n\n"
      "[convolutional]\nfilters=32\nsize=3\nstride=1\npad=1\nactivation=leaky\n\n"
      "[route]\nlayers = -1,-2\n\n"
      "[shortcut]\nfrom=-3\nactivation=linear\n\n"
      "[convolutional]\nsize=1\nstride=1\npad=1\nfilters=255\nactivation=linear\n\n"
      "[yolo]\nmask = 3,4,5\nanchors = 10,14,  23,27,  37,58,  81,82,  135,169,  344,319\nclasses=80\nnum=6\n\n"
      "[route]\nlayers = 4\n\n[upsample]\nstride=2\n\n[route]\nlayers = -1, 1\n\n"
      "[convolutional]\nsize=1\nstride=1\npad=1\nfilters=255\nactivation=linear\n\n"
      "[yolo]\nmask = 0,1,2\nanchors = 10,14,  23,27,  37,58,  81,82,  135,169,  344,319\nclasses=80\nnum=6\n";
  const Status tiny = checkDarknetCfg("yolov4-tiny.cfg", v4tiny);
  EXPECT_TRUE(tiny) << (tiny ? "" : tiny.error().what());
}

}  // namespace
}  // namespace ogsgg
