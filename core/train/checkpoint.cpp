#include "core/train/checkpoint.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "core/util/text.h"

namespace ogsgg {
namespace {

namespace fs = std::filesystem;

const std::string* metadataOf(const SafeTensors& st, const std::string& file, const char* key, Status& status) {
  auto it = st.metadata.find(key);
  if (it == st.metadata.end()) status = makeFileError(file, std::string("has no \"") + key + "\" in its metadata: not a checkpoint of ogsgg train");
  return it == st.metadata.end() ? nullptr : &it->second;
}

Status wholeNumber(const SafeTensors& st, const std::string& file, const char* key, long long lo, long long hi, int& out) {
  Status status = okStatus();
  const std::string* text = metadataOf(st, file, key, status);
  if (!text) return status;
  long long v = 0;
  const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), v);
  if (ec != std::errc() || end != text->data() + text->size() || text->empty())
    return makeFileError(file, std::string("metadata \"") + key + "\" is \"" + printable(*text, 40) + "\", not a whole number");
  if (v < lo || v > hi)
    return makeFileError(file, std::string("metadata \"") + key + "\" is " + *text + ", out of range (" + std::to_string(lo) + " to " + std::to_string(hi) + ")");
  out = static_cast<int>(v);
  return okStatus();
}

}  // namespace

std::string Checkpoint::lastPath(const std::string& dir) { return (fs::path(dir) / "last.safetensors").string(); }
std::string Checkpoint::bestPath(const std::string& dir) { return (fs::path(dir) / "best.safetensors").string(); }
std::string Checkpoint::optimizerPath(const std::string& dir) { return (fs::path(dir) / "optimizer.pt").string(); }

Result<Checkpoint> Checkpoint::read(const std::string& dir, int epochs, int patience) {
  const std::string lastFile = lastPath(dir);
  auto last = SafeTensors::read(lastFile);
  if (!last) return last.error();
  auto best = SafeTensors::read(bestPath(dir));
  if (!best) return best.error();
  Checkpoint c;
  if (auto s = wholeNumber(*last, lastFile, "epoch", std::numeric_limits<int>::min(), std::numeric_limits<int>::max(), c.epoch); !s) return s.error();
  if (c.epoch < 1 || c.epoch > epochs)
    return makeFileError(lastFile, "the checkpoint is at epoch " + std::to_string(c.epoch) + ", but --epochs is " + std::to_string(epochs) +
                                       ": nothing is left to train (give more epochs, or start afresh)");
  if (auto s = wholeNumber(*last, lastFile, "since_best", 0, patience, c.sinceBest); !s) return s.error();
  Status status = okStatus();
  const std::string* loss = metadataOf(*last, lastFile, "best_loss", status);
  if (!loss) return status.error();
  const auto [end, ec] = std::from_chars(loss->data(), loss->data() + loss->size(), c.bestLoss);
  if (ec != std::errc() || end != loss->data() + loss->size() || loss->empty() || !std::isfinite(c.bestLoss) || c.bestLoss < 0)
    return makeFileError(lastFile, "metadata \"best_loss\" is \"" + printable(*loss, 40) + "\", not a finite loss of 0 or more");
  std::istringstream in(last->metadata["history"]);  // "epoch,train,val epoch,train,val ..."
  EpochReport r;
  char comma;
  while (in >> r.epoch >> comma >> r.trainLoss >> comma >> r.valLoss) c.history.push_back(r);
  c.last = std::move(last).value();
  c.best = std::move(best).value();
  return c;
}

Status Checkpoint::write(const std::string& dir) const {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return makeFileError(dir, "cannot be made for the checkpoint (" + ec.message() + ")");
  SafeTensors withState = last;
  withState.metadata["epoch"] = std::to_string(epoch);
  withState.metadata["best_loss"] = std::to_string(bestLoss);
  withState.metadata["since_best"] = std::to_string(sinceBest);
  std::string h;
  for (const EpochReport& e : history) h += std::to_string(e.epoch) + "," + std::to_string(e.trainLoss) + "," + std::to_string(e.valLoss) + " ";
  withState.metadata["history"] = h;
  if (auto s = withState.write(lastPath(dir)); !s) return s;
  return best.write(bestPath(dir));
}

std::string lossCsv(const std::vector<EpochReport>& history) {
  std::ostringstream out;
  out << "epoch,train_loss,val_loss\n";
  for (const EpochReport& r : history) out << r.epoch << "," << r.trainLoss << "," << r.valLoss << "\n";
  return out.str();
}

}  // namespace ogsgg
