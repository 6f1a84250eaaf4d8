#pragma once
// What `ogsgg train --checkpoint DIR` keeps after each epoch, and reads back on --resume: last.safetensors
// (the weights, with the epoch, the best validation loss, the epochs since it and the loss history in its
// metadata), best.safetensors, and optimizer.pt (LibTorch's AdamW state: core/train/trainer.cpp saves it).
// A checkpoint is outside data when it is read: every number is checked and named when wrong.

#include <string>
#include <vector>

#include "core/model/safetensors.h"
#include "core/train/trainer.h"

namespace ogsgg {

struct Checkpoint {
  SafeTensors last, best;
  int epoch = 0;           // the epochs done
  double bestLoss = 0;     // the best validation loss so far
  int sinceBest = 0;       // epochs since it
  std::vector<EpochReport> history;

  static std::string lastPath(const std::string& dir);
  static std::string bestPath(const std::string& dir);
  static std::string optimizerPath(const std::string& dir);

  /** Reads DIR's state for a run of `epochs` epochs with early-stopping `patience`: an epoch in [1, epochs],
   *  epochs since the best in [0, patience], a finite best loss of 0 or more; errors name the file. */
  static Result<Checkpoint> read(const std::string& dir, int epochs, int patience);
  /** Writes last.safetensors (with the metadata) and best.safetensors, each atomically; the folder is made. */
  Status write(const std::string& dir) const;
};

/** The loss curve as `--loss-csv` writes it: a header and one line per epoch. */
std::string lossCsv(const std::vector<EpochReport>& history);

}  // namespace ogsgg
