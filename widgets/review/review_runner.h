#pragma once
// Runs the review (core/curate/review.h) and the "annotate next" ranking (core/curate/acquisition.h) of the
// document off the UI thread: on a snapshot of the dataset, with the predict view's model (loaded in the worker if it
// is not yet), cancellable; the newest run wins and a cancelled or superseded one is dropped when it ends. The model's
// tables of the images not edited since the last run (same revision, same model) are kept, so a refresh after an
// edit predicts only the edited images again.

#include <atomic>
#include <map>
#include <memory>
#include <optional>

#include <QObject>
#include <QString>

#include "core/curate/acquisition.h"
#include "core/curate/review.h"

namespace ogsgg {

class AnnotationDocument;
class BackgroundLoader;
class PredictionRunner;

/** The model's tables of the last run: image id -> (its revision then, the table). */
struct ReviewPredictionCache {
  std::string model;
  std::map<std::string, std::pair<int, ScoreTable>> tables;
};

class ReviewRunner : public QObject {
  Q_OBJECT
 public:
  ReviewRunner(AnnotationDocument* document, PredictionRunner* predictions, QObject* parent = nullptr);
  ~ReviewRunner() override;

  /** A new run on the document as it is now (one in progress is cancelled). */
  void start();
  void cancel();
  /** A new dataset: cancels a run and forgets the last one's findings, ranking and tables, which were of the old one. */
  void forget();
  bool isRunning() const { return m_running; }
  /** The last finished run: its findings, the dataset it saw, and the images without triplets ranked to annotate next. */
  const ReviewReport* report() const { return m_report ? &*m_report : nullptr; }
  const Dataset& reviewed() const { return m_reviewed; }
  const std::vector<ImageAcquisition>& annotateNext() const { return m_next; }
  /** The model's name, or "" when the review ran without one. */
  const QString& modelName() const { return m_model; }

 signals:
  void started();
  void finished();
  void failed(const QString& message);

 private:
  AnnotationDocument* m_document;
  PredictionRunner* m_predictions;
  BackgroundLoader* m_loader;
  std::shared_ptr<std::atomic<bool>> m_cancel;
  bool m_running = false;
  std::optional<ReviewReport> m_report;
  Dataset m_reviewed;
  std::vector<ImageAcquisition> m_next;
  QString m_model;
  std::shared_ptr<const ReviewPredictionCache> m_cache;
};

}  // namespace ogsgg
