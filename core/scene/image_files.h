#pragma once
// Where a dataset's images are, in one place for the CLI, the experiment and the studio: the image
// file extensions we read, the default folder (images/ beside the dataset), and an image's file by id.

#include <string>
#include <vector>

#include "core/util/result.h"

namespace ogsgg {

/** ".png", ".jpg", ".jpeg", ".bmp", ".tif": what image folders are searched for. */
const std::vector<std::string>& imageExtensions();
/** Whether a file name ends in one of imageExtensions(), in any letter case. */
bool isImageFileName(const std::string& name);
/** `images/` beside a dataset file, or beside a dataset folder ("folder/" names the folder). */
std::string imagesDirBeside(const std::string& dataset);
/** `dir/<id>` as given, else with each of imageExtensions(); an error lists what was tried. */
Result<std::string> findImage(const std::string& dir, const std::string& id);

}  // namespace ogsgg
