#include "widgets/predict/prediction_runner.h"

#include <utility>

#include <QFileInfo>
#include <QFutureWatcher>
#include <QtConcurrent>

#include "core/util/text.h"
#include "widgets/predict/background_loader.h"
#include "widgets/annotate/annotation_document.h"

namespace ogsgg {
namespace {

struct Outcome {
  bool ok = false;
  ScoreTable scores;
  QString error;
};

// What a worker needs of the dataset: its vocabularies, copied (the document may change meanwhile).
Dataset vocabularyOf(const Dataset& d) {
  Dataset v;
  v.classes = d.classes;
  v.predicates = d.predicates;
  return v;
}

}  // namespace

PredictionRunner::PredictionRunner(AnnotationDocument* document, QObject* parent)
    : QObject(parent), m_document(document), m_loader(new BackgroundLoader(this)) {
  connect(document, &AnnotationDocument::reset, this, [this] {
    m_scores.clear();
    emit changed(-1);
  });
  connect(document, &AnnotationDocument::imageEdited, this, [this](int i) {
    m_scores.erase(i);  // the boxes changed: the prediction is stale
    emit changed(i);
  });
}

void PredictionRunner::setDefaultModel(const QString& weights, const QString& vectors) {
  m_weights = weights;
  m_vectors = vectors;
  m_model.reset();
}

QString PredictionRunner::modelName() const {
  if (m_predictions) return tr("predictions of %1").arg(QFileInfo(m_importedFile).fileName());
  if (m_imported) return tr("imported scores");
  return QFileInfo(m_weights).completeBaseName();
}

bool PredictionRunner::isLoading() const { return m_loader->isLoading(); }

void PredictionRunner::loadModel(const QString& weights) {
  m_loader->load<std::shared_ptr<const LoadedModel>>(
      [weights = weights.toStdString(), vectors = m_vectors.toStdString()] { return LoadedModel::load(weights, vectors); },
      [this, weights](Result<std::shared_ptr<const LoadedModel>> m) {
        if (!m) {
          m_waiting = -1;
          emit failed(QString::fromStdString(m.error().what()));
          return;
        }
        m_model = *m;
        m_weights = weights;
        m_imported.reset();
        m_scores.clear();
        emit changed(-1);
        emit modelLoaded(modelName());
        if (m_waiting >= 0) run(std::exchange(m_waiting, -1));
      });
}

bool PredictionRunner::importScores(const QString& path, QString* error) {
  // Columns in the document's predicate order now (named ones by name, NaN where the file has none);
  // unnamed columns must already be that many. Named after the document's predicates from here on, so a
  // vocabulary that grows later gets NaN columns for the new predicates.
  auto s = readScoresFor(path.toStdString(), m_document->dataset(), {MissingColumn::NaN, false});
  if (!s) {
    if (error) *error = QString::fromStdString(s.error().what());
    return false;
  }
  m_imported = std::move(s).value();
  m_predictions.reset();
  m_importedFile = path;
  m_scores.clear();
  m_loader->cancel();  // a model still loading would replace the scores just imported
  m_waiting = -1;
  emit changed(-1);
  return true;
}

bool PredictionRunner::importPredictions(const ModelPredictionsSource& source, QString* error, QStringList* notes) {
  const Ontology* ontology = m_document->ontology();
  if (!ontology && (!source.predicateMap.empty() || !source.classMap.empty())) {
    if (error) *error = tr("open an ontology first: the maps name its classes and predicates");
    return false;
  }
  std::vector<std::string> said;
  auto read = ontology ? readModelPredictions(source, *ontology, m_document->dataset().predicates, &said)
                       : readSgbPredictions(source.predictions, source.info.empty() ? predictionInfoPathFor(source.predictions) : source.info,
                                            m_document->dataset().predicates);
  if (!read) {
    if (error) *error = QString::fromStdString(read.error().what());
    return false;
  }
  if (!ontology && !read->unmatchedPredicates.empty())
    said.push_back("the model's predicates " + join(read->unmatchedPredicates, ", ") + " are not the test set's: not ranked");
  if (notes)
    for (const std::string& n : said) notes->push_back(QString::fromStdString(n));
  const QString path = QString::fromStdString(source.predictions);
  m_predictions = std::move(read).value();
  m_imported.reset();
  m_importedFile = path;
  m_scores.clear();
  m_loader->cancel();
  m_waiting = -1;
  emit changed(-1);
  return true;
}

const SceneGraph* PredictionRunner::predictedImage(int image) const {
  if (!m_predictions || image < 0 || image >= m_document->imageCount()) return nullptr;
  const std::string& id = m_document->image(image).id;
  for (const SceneGraph& g : m_predictions->detections.images)
    if (g.id == id && m_predictions->scores.images.count(id)) return &g;
  return nullptr;
}

const ScoreTable* PredictionRunner::scores(int image) {
  auto it = m_scores.find(image);
  if (it == m_scores.end()) return nullptr;
  // A table from before the vocabulary changed (an edit elsewhere named a new predicate, or undid one) is stale.
  if (image < 0 || image >= m_document->imageCount() || it->second.predicates() != m_document->dataset().predicates.size() ||
      it->second.objects() != static_cast<int>(m_document->image(image).objects.size())) {
    m_scores.erase(it);
    return nullptr;
  }
  return &it->second;
}

void PredictionRunner::predict(int image) {
  auto fail = [this](const QString& message) {
    QMetaObject::invokeMethod(this, [this, message] { emit failed(message); }, Qt::QueuedConnection);
  };
  if (image < 0 || image >= m_document->imageCount()) return fail(tr("no image to predict"));
  const SceneGraph& g = m_document->image(image);
  if (m_predictions) {  // nothing to run: the imported output has the image, or not
    if (!predictedImage(image)) return fail(tr("the predictions have no image %1 with two or more boxes").arg(QString::fromStdString(printable(g.id, 80))));
    QMetaObject::invokeMethod(this, [this, image] { emit predicted(image); }, Qt::QueuedConnection);
    return;
  }
  if (m_imported) {
    auto it = m_imported->images.find(g.id);
    if (it == m_imported->images.end() || it->second.rows() != static_cast<int>(g.objects.size() * (g.objects.size() - 1)))
      return fail(tr("the score file has no table of the right size for image %1").arg(QString::fromStdString(printable(g.id, 80))));
    // In the vocabulary's current order: NaN for predicates added since the import.
    auto aligned = alignScores(it->second, m_imported->predicates, m_document->dataset().predicates.names(), MissingColumn::NaN);
    m_scores[image] = aligned ? std::move(aligned).value() : ScoreTable(it->second.objects(), m_document->dataset().predicates.size());
    QMetaObject::invokeMethod(this, [this, image] { emit predicted(image); }, Qt::QueuedConnection);
    return;
  }
  if (!m_model) {  // loaded first, off the UI thread; the prediction follows
    m_waiting = image;
    if (!m_loader->isLoading()) loadModel(m_weights);
    return;
  }
  run(image);
}

void PredictionRunner::run(int image) {
  if (image < 0 || image >= m_document->imageCount()) return;
  ++m_running;
  const SceneGraph& g = m_document->image(image);
  // The worker owns copies of what it reads; the watcher is ours, so a result that arrives after we are
  // gone is dropped with it. One that arrives after its image changed is dropped too.
  auto* watcher = new QFutureWatcher<Outcome>(this);
  connect(watcher, &QFutureWatcher<Outcome>::finished, this,
          [this, watcher, image, generation = m_document->generation(), revision = m_document->revision(image)] {
            const Outcome out = watcher->result();
            watcher->deleteLater();
            --m_running;
            if (generation != m_document->generation() || revision != m_document->revision(image)) {
              emit changed(image);  // stale: the status says what to do again
              return;
            }
            if (!out.ok) {
              emit failed(out.error);
              return;
            }
            m_scores[image] = out.scores;
            emit predicted(image);
          });
  watcher->setFuture(QtConcurrent::run([model = m_model, vocab = vocabularyOf(m_document->dataset()), g, file = m_document->imageFile(image).toStdString()] {
    auto r = predictImage(*model, vocab, g, file);
    if (!r) return Outcome{false, {}, QString::fromStdString(r.error().what())};
    return Outcome{true, std::move(r).value(), {}};
  }));
}

bool PredictionRunner::exportScores(const QString& path, QString* error) const {
  ScoreSet set;
  set.predicates = m_document->dataset().predicates.names();
  for (const auto& [i, t] : m_scores) set.images[m_document->image(i).id] = t;
  if (auto s = writeScores(set, path.toStdString()); !s) {
    if (error) *error = QString::fromStdString(s.error().what());
    return false;
  }
  return true;
}

}  // namespace ogsgg
