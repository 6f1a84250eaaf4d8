#pragma once
// Model-assisted annotation for the studio: a detector's proposals for one image (D) or all (Shift+D,
// cancellable) and the network's triplet suggestions (S, refreshed after each edit of the image), both off
// the UI thread; and the review of them: a current item (Tab moves on), accept (Enter / A), reject (X),
// accept all proposals at or above a threshold, accept the top N suggestions. What is accepted or rejected
// goes through the document's undo stack.

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include <QFuture>
#include <QObject>

#include "core/detect/detection.h"
#include "core/detect/detector_labels.h"
#include "core/inspect/triplet_suggestions.h"
#include "widgets/annotate/image_assist.h"

namespace ogsgg {

class AnnotationDocument;
class BackgroundLoader;
class PredictionRunner;
struct LoadedModel;

class AssistController : public QObject {
  Q_OBJECT
 public:
  AssistController(AnnotationDocument* document, PredictionRunner* runner, QObject* parent = nullptr);
  ~AssistController() override;

  /** The detector and how its classes become dataset classes (shared with worker threads). A detection
   *  running with the old one is cancelled, not waited for: what it still finds is dropped. */
  void setDetector(std::shared_ptr<ObjectDetector> detector, DetectorLabels labels);
  /** A Darknet or ONNX detector through OpenCV dnn, with an optional class map, read in a worker (the
   *  studio's one policy for models, BackgroundLoader): detectorLoaded(name) or failed(message) follows. */
  void loadDetector(const QString& model, const QString& weights, const QString& names, const QString& classMap, const QString& mapName);
  bool isLoading() const;

  /** The network that suggests triplets (default: the predict view's model), loaded off the UI thread on first use;
   *  empty `vectors` keeps the ones set before (or the predict view's). */
  void setSuggestionModel(const QString& weights, const QString& vectors);

  /** Proposals from a pre-annotated dataset (what `ogsgg detect` writes) for the images of the same id; returns how many images got some. */
  int importProposals(const QString& path, QString* error);

  void setImage(int image);
  int image() const { return m_image; }
  /** Proposals for the current image; detected(image) or failed(message) follows. */
  void detect();
  /** Proposals for every image, one after another; cancelDetection() stops after the image in hand. */
  void detectAll();
  void cancelDetection() { m_cancel->store(true); }
  /** Suggestions for the current image, refreshed after each of its edits from now on. */
  void suggest();
  bool isSuggesting() const { return m_suggesting; }
  /** The current image's suggestions not yet accepted or rejected, best first. */
  std::vector<Suggestion> suggestions() const;

  /** The item under review: a proposal or a suggestion of the current image. */
  struct Item {
    enum class Kind { Proposal, Suggestion } kind = Kind::Proposal;
    int index = 0;  // into the document's proposals, or into suggestions()
    bool operator==(const Item&) const = default;
  };
  std::optional<Item> current() const;
  /** What is under review, as the line over the canvas says it: "Suggestion 2 of 9: person 1 sitting on chair 2,
   *  score 0.83" or "Proposal 3 of 11: chair? 0.87"; empty with nothing to review. */
  QString describeCurrent() const;
  /** What the canvas shows for the current image's review. */
  CanvasReview review() const;
  /** Tab: the next item (proposals first, then suggestions), wrapping. */
  void next();
  bool acceptCurrent();
  /** The current proposal, accepted as `className` (the class picker's choice). */
  bool acceptCurrentAs(const QString& className);
  /** The current suggestion's fact stated the other way round, as the dataset's convention may want it: a symmetric
   *  predicate with subject and object swapped, or the inverse predicate (on top of → below). False when it has none. */
  bool acceptCurrentReversed();
  /** That other statement of a suggestion, if the ontology gives one. */
  std::optional<Triplet> reversed(const Triplet& triplet) const;
  bool rejectCurrent();
  int acceptProposalsAbove(float threshold);
  int acceptTopSuggestions(int n);

 signals:
  void detected(int image);
  void detectionFinished(bool cancelled);
  void detectionProgress(int done, int total);
  void detectorLoaded(const QString& name);
  void suggestionsChanged(int image);
  void currentChanged();
  void failed(const QString& message);

 private:
  void runDetection(const std::vector<int>& images);
  void startSuggesting();
  void clampCurrent();

  AnnotationDocument* m_document;
  PredictionRunner* m_runner;
  std::shared_ptr<ObjectDetector> m_detector;
  std::shared_ptr<std::mutex> m_detectorMutex = std::make_shared<std::mutex>();  // OpenCV's Net runs one pass at a time
  DetectorLabels m_labels;
  int m_image = -1;
  std::shared_ptr<std::atomic<bool>> m_cancel = std::make_shared<std::atomic<bool>>(false);
  QFuture<void> m_detection;               // the detection in hand
  std::vector<QFuture<void>> m_cancelled;  // older ones still finishing their image: waited for at the end only
  int m_detectorGeneration = 0;            // a new detector: results of the old one are dropped
  BackgroundLoader* m_detectorLoader;
  BackgroundLoader* m_modelLoader;
  std::map<int, std::vector<Suggestion>> m_suggestions;  // per image, as last computed
  std::map<int, bool> m_following;                       // images whose suggestions refresh after edits
  bool m_suggesting = false, m_again = false;
  static constexpr int kLimit = 12;  // suggestions shown at once; more come as these are accepted or rejected
  std::optional<Item> m_current;
  std::shared_ptr<const LoadedModel> m_model;  // loaded by the first suggestion's worker
  QString m_weights, m_vectors;                // empty: the predict view's
  int m_generation = 0;                        // a new dataset: results of older work are dropped
};

}  // namespace ogsgg
