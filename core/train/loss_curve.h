#pragma once
// The training and validation loss per epoch as a PNG plot.

#include <string>
#include <vector>

#include "core/train/trainer.h"

namespace ogsgg {

Status writeLossCurvePng(const std::vector<EpochReport>& epochs, const std::string& path);

}  // namespace ogsgg
