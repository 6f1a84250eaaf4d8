// Where a dataset's images are: extensions in any case, images/ beside a file or a folder.

#include "core/scene/image_files.h"

#include <gtest/gtest.h>

namespace ogsgg {
namespace {

TEST(ImageFiles, ExtensionsInAnyCase) {
  EXPECT_TRUE(isImageFileName("a/1.png"));
  EXPECT_TRUE(isImageFileName("IMG_0001.JPG"));
  EXPECT_TRUE(isImageFileName("scan.Tif"));
  EXPECT_FALSE(isImageFileName("notes.txt"));
  EXPECT_FALSE(isImageFileName("png"));
  EXPECT_FALSE(isImageFileName("archive.png.xz"));
}

TEST(ImageFiles, ImagesBesideADatasetFileOrFolder) {
  EXPECT_EQ(imagesDirBeside("data/robot.json"), "data/images");
  EXPECT_EQ(imagesDirBeside("data/teresa/"), "data/images");
  EXPECT_EQ(imagesDirBeside("data/teresa"), "data/images");
  EXPECT_EQ(imagesDirBeside("robot.json"), "images");
}

}  // namespace
}  // namespace ogsgg
