#pragma once
// Where the predict view's scores come from: a scene graph model (loaded off the UI thread on first use or
// when picked, through BackgroundLoader; run on one image's annotated boxes off the UI thread) or an
// imported score file. Holds the score table of each image predicted so far and drops it when the image's
// boxes or the vocabulary change, since it no longer fits; a prediction that comes back after its image
// was edited, or after another dataset was opened, is dropped, never shown as current.

#include <map>
#include <memory>
#include <optional>

#include <QObject>
#include <QString>
#include <QStringList>

#include "core/inspect/loaded_model.h"
#include "core/scores/score_table.h"
#include "core/pipeline/model_predictions.h"
#include "core/scores/sgb_predictions.h"

namespace ogsgg {

class AnnotationDocument;
class BackgroundLoader;

class PredictionRunner : public QObject {
  Q_OBJECT
 public:
  explicit PredictionRunner(AnnotationDocument* document, QObject* parent = nullptr);

  /** The weights and vectors used until setModel() picks others (loaded on the first prediction). */
  void setDefaultModel(const QString& weights, const QString& vectors);
  /** Loads other weights in a worker: modelLoaded() or failed() follows; until then the old model stays. */
  void loadModel(const QString& weights);
  bool isLoading() const;
  /** Uses a score file's tables for the images it has, instead of a model. */
  bool importScores(const QString& path, QString* error);
  /** Uses a model's own output with its boxes (Scene-Graph-Benchmark's custom_prediction.json, its
   *  custom_data_info.json beside it or named): the predict view draws its graphs on those boxes. The model's
   *  names go through the source's predicate and class maps when given (they need the document's ontology);
   *  `notes` gets the maps' warnings and the model's predicates that no dataset predicate takes. */
  bool importPredictions(const ModelPredictionsSource& source, QString* error, QStringList* notes = nullptr);
  bool importPredictions(const QString& path, QString* error) { return importPredictions(ModelPredictionsSource{path.toStdString()}, error); }
  /** The imported predictions' boxes of the document's image `image` (by id), with their table; null when none. */
  const SceneGraph* predictedImage(int image) const;
  const PredictionsWithBoxes* predictions() const { return m_predictions ? &*m_predictions : nullptr; }
  /** Scores the document's image `image`: predicted(image) or failed(message) follows, queued. */
  void predict(int image);
  bool isPredicting() const { return m_running > 0; }
  /** The image's table, columns in the document's predicate order; null when not predicted or stale. */
  const ScoreTable* scores(int image);
  bool exportScores(const QString& path, QString* error) const;
  QString modelName() const;

  /** The model if it is loaded (never loads it: workers that need it load it themselves off the UI thread). */
  std::shared_ptr<const LoadedModel> loadedModel() const { return m_model; }
  const QString& weightsPath() const { return m_weights; }
  const QString& vectorsPath() const { return m_vectors; }
  const std::optional<ScoreSet>& imported() const { return m_imported; }
  const QString& importedFile() const { return m_importedFile; }

 signals:
  void predicted(int image);
  void failed(const QString& message);
  void modelLoaded(const QString& name);
  /** Tables were dropped or the source changed: image −1 means every image. */
  void changed(int image);

 private:
  AnnotationDocument* m_document;
  QString m_weights, m_vectors;
  std::shared_ptr<const LoadedModel> m_model;
  std::optional<ScoreSet> m_imported;  // columns named after the document's predicates when imported
  std::optional<PredictionsWithBoxes> m_predictions;  // columns: the document's predicates when imported
  QString m_importedFile;
  std::map<int, ScoreTable> m_scores;  // per image of the document
  int m_running = 0;
  BackgroundLoader* m_loader;
  int m_waiting = -1;  // the image to predict once the model has loaded
  void run(int image);
};

}  // namespace ogsgg
