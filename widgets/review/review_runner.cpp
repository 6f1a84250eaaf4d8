#include "widgets/review/review_runner.h"

#include <QFileInfo>

#include "core/inspect/loaded_model.h"
#include "core/model/model_scores.h"
#include "widgets/annotate/annotation_document.h"
#include "widgets/predict/background_loader.h"
#include "widgets/predict/prediction_runner.h"

namespace ogsgg {

namespace {

struct Outcome {
  ReviewReport report;
  Dataset reviewed;
  std::vector<ImageAcquisition> next;
  QString model;
};

}  // namespace

ReviewRunner::ReviewRunner(AnnotationDocument* document, PredictionRunner* predictions, QObject* parent)
    : QObject(parent), m_document(document), m_predictions(predictions), m_loader(new BackgroundLoader(this)) {}

ReviewRunner::~ReviewRunner() { cancel(); }

void ReviewRunner::cancel() {
  if (m_cancel) m_cancel->store(true);
  m_loader->cancel();
  m_running = false;
}

void ReviewRunner::start() {
  cancel();
  if (!m_document->ontology()) {
    emit failed(tr("open an ontology first: the review checks the annotation against it"));
    return;
  }
  m_cancel = std::make_shared<std::atomic<bool>>(false);
  m_running = true;
  emit started();
  // The worker holds only copies: the dataset as it is now, the ontology, the model and the flag.
  auto cancelled = m_cancel;
  Dataset snapshot = m_document->dataset();
  std::shared_ptr<const Ontology> ontology = m_document->ontologyPtr();
  std::shared_ptr<const LoadedModel> model = m_predictions ? m_predictions->loadedModel() : nullptr;
  const std::string weights = m_predictions ? m_predictions->weightsPath().toStdString() : std::string();
  const std::string vectors = m_predictions ? m_predictions->vectorsPath().toStdString() : std::string();
  const std::string imagesDir = m_document->imagesDir().toStdString();
  const Semantics semantics = m_document->semantics();
  m_loader->load<Outcome>(
      [=, snapshot = std::move(snapshot)]() mutable -> Result<Outcome> {
        RunOptions run;
        run.progress = [cancelled](size_t, size_t) { return !cancelled->load(); };
        if (!model && !weights.empty()) {
          auto loaded = LoadedModel::load(weights, vectors);
          if (!loaded) return loaded.error();
          model = *loaded;
        }
        std::optional<ScoreSet> scores;
        if (model) {
          PredictOptions p;
          p.run = run;
          p.imagesDir = imagesDir;
          p.backbone = model->backbone.get();
          auto predicted = predictDataset(*model->model, snapshot, *model->vectors, p);
          if (!predicted) return predicted.error();
          scores = std::move(predicted).value();
          if (auto s = fitScores(*scores, snapshot, model->path, {MissingColumn::NaN, true}); !s) return s.error();
        }
        ReviewOptions o;
        o.semantics = semantics;
        o.run = run;
        auto report = reviewDataset(snapshot, *ontology, scores ? &*scores : nullptr, nullptr, o);
        if (!report) return report.error();
        Outcome out{std::move(report).value(), {}, {}, model ? QFileInfo(QString::fromStdString(model->path)).fileName() : QString()};
        if (scores) {  // the images without triplets, ranked to annotate next against those with
          Dataset pool, annotated;
          pool.classes = annotated.classes = snapshot.classes;
          pool.predicates = annotated.predicates = snapshot.predicates;
          std::vector<size_t> poolIndex;
          for (size_t i = 0; i < snapshot.images.size(); ++i) {
            if (snapshot.images[i].triplets.empty()) {
              pool.images.push_back(snapshot.images[i]);
              poolIndex.push_back(i);
            } else {
              annotated.images.push_back(snapshot.images[i]);
            }
          }
          AcquisitionOptions a;
          a.semantics = semantics;
          a.run = run;
          auto ranked = rankPool(pool, *scores, annotated, *ontology, a);
          if (!ranked) return ranked.error();
          for (ImageAcquisition& x : *ranked) x.image = poolIndex[x.image];  // indices into the document's images
          out.next = std::move(ranked).value();
        }
        out.reviewed = std::move(snapshot);
        return out;
      },
      [this](Result<Outcome> r) {
        m_running = false;
        if (!r) {
          if (!r.error().cancelled) emit failed(QString::fromStdString(r.error().what()));
          return;
        }
        m_report = std::move(r->report);
        m_reviewed = std::move(r->reviewed);
        m_next = std::move(r->next);
        m_model = r->model;
        emit finished();
      });
}

}  // namespace ogsgg
