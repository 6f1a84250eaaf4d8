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
  std::shared_ptr<const ReviewPredictionCache> cache;
  ReviewReport report;
  Dataset reviewed;
  std::vector<ImageAcquisition> next;
  QString model;
};

}  // namespace

ReviewRunner::ReviewRunner(AnnotationDocument* document, PredictionRunner* predictions, QObject* parent)
    : QObject(parent), m_document(document), m_predictions(predictions), m_loader(new BackgroundLoader(this)) {}

ReviewRunner::~ReviewRunner() { cancel(); }

void ReviewRunner::forget() {
  cancel();
  m_report.reset();
  m_reviewed = {};
  m_next.clear();
  m_model.clear();
  m_cache.reset();
}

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
  std::vector<int> revisions(static_cast<size_t>(m_document->imageCount()));
  for (int i = 0; i < m_document->imageCount(); ++i) revisions[static_cast<size_t>(i)] = m_document->revision(i);
  std::shared_ptr<const ReviewPredictionCache> cache = m_cache;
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
        auto kept = std::make_shared<ReviewPredictionCache>();
        if (model) {
          // Only the images edited since the last run (or new, or of another shape) are predicted again.
          const int P = snapshot.predicates.size();
          const bool sameModel = cache && cache->model == model->path;
          Dataset todo;
          todo.classes = snapshot.classes;
          todo.predicates = snapshot.predicates;
          for (size_t i = 0; i < snapshot.images.size(); ++i) {
            const SceneGraph& g = snapshot.images[i];
            if (g.objects.size() < 2) continue;
            if (sameModel) {
              auto it = cache->tables.find(g.id);
              if (it != cache->tables.end() && it->second.first == revisions[i] && it->second.second.objects() == static_cast<int>(g.objects.size()) &&
                  it->second.second.predicates() == P)
                continue;
            }
            todo.images.push_back(g);
          }
          ScoreSet predicted;
          if (!todo.images.empty()) {
            PredictOptions p;
            p.run = run;
            p.imagesDir = imagesDir;
            p.backbone = model->backbone.get();
            auto fresh = predictDataset(*model->model, todo, *model->vectors, p);
            if (!fresh) return fresh.error();
            if (auto s = fitScores(*fresh, todo, model->path, {MissingColumn::NaN, true}); !s) return s.error();
            predicted = std::move(fresh).value();
          }
          scores.emplace();
          scores->predicates = snapshot.predicates.names();
          kept->model = model->path;
          for (size_t i = 0; i < snapshot.images.size(); ++i) {
            const SceneGraph& g = snapshot.images[i];
            if (g.objects.size() < 2) continue;
            auto fresh = predicted.images.find(g.id);
            const ScoreTable& table = fresh != predicted.images.end() ? fresh->second : cache->tables.at(g.id).second;
            scores->images[g.id] = table;
            kept->tables[g.id] = {revisions[i], table};
          }
        }
        ReviewOptions o;
        o.semantics = semantics;
        o.run = run;
        auto report = reviewDataset(snapshot, *ontology, scores ? &*scores : nullptr, nullptr, o);
        if (!report) return report.error();
        Outcome out{kept, std::move(report).value(), {}, {}, model ? QFileInfo(QString::fromStdString(model->path)).fileName() : QString()};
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
        m_cache = r->cache;
        emit finished();
      });
}

}  // namespace ogsgg
