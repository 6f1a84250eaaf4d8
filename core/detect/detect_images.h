#pragma once
// `ogsgg detect`: a detector over a folder of images, giving a pre-annotated dataset (boxes with their
// confidences, no triplets) that the studio opens for review.

#include <string>
#include <vector>

#include "core/detect/detection.h"
#include "core/detect/detector_labels.h"
#include "core/scene/dataset.h"
#include "core/util/parallel.h"

namespace ogsgg {

enum class Unmapped { Drop, Keep };  // Keep: under the detector's own class name

/** A detection's class in `labels.classes`, growing `classes` for a kept unmapped one; -1 when dropped. */
int datasetClassOf(const DetectorLabels& labels, int detectorClass, Unmapped unmapped, Vocabulary& classes);

/** The image files of a folder (by imageExtensions()), sorted by name; an error when there are none. */
Result<std::vector<std::string>> imageFilesIn(const std::string& dir);

/** One image per file, id = the file name without its extension. run.progress sees (done, total) and may cancel. */
Result<Dataset> detectImages(ObjectDetector& detector, const DetectorLabels& labels, const std::vector<std::string>& files, Unmapped unmapped,
                             const RunOptions& run = {});

}  // namespace ogsgg
