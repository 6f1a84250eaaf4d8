#include "widgets/assist/assist_controller.h"

#include <QFileInfo>
#include <QFutureWatcher>
#include <QUndoStack>
#include <QtConcurrent>

#include "core/detect/dnn_detector.h"
#include "core/scene/formats/dataset_format.h"
#include "core/image/image_codecs.h"
#include "core/inspect/loaded_model.h"
#include "core/ontology/pair_predicates.h"
#include "widgets/annotate/annotation_document.h"
#include "widgets/predict/background_loader.h"
#include "widgets/predict/prediction_runner.h"

namespace ogsgg {
namespace {

std::vector<Proposal> proposalsOf(const std::vector<Detection>& found, const DetectorLabels& labels) {
  std::vector<Proposal> out;
  for (const Detection& d : found) {
    if (!labels.known(d.label)) continue;
    const int cls = labels.classFor(d.label);
    out.push_back({cls >= 0 ? labels.classes.name(cls) : std::string(), labels.detectorNames[static_cast<size_t>(d.label)], d.confidence, d.box});
  }
  return out;
}

struct SuggestOutcome {
  std::vector<Suggestion> suggestions;
  std::shared_ptr<const LoadedModel> model;
  QString error;
};

}  // namespace

AssistController::AssistController(AnnotationDocument* document, PredictionRunner* runner, QObject* parent)
    : QObject(parent), m_document(document), m_runner(runner), m_detectorLoader(new BackgroundLoader(this)), m_modelLoader(new BackgroundLoader(this)) {
  connect(document, &AnnotationDocument::reset, this, [this] {
    m_cancel->store(true);
    m_suggestions.clear();
    m_following.clear();
    m_current.reset();
    ++m_generation;
    emit currentChanged();
  });
  connect(document, &AnnotationDocument::imageEdited, this, [this](int i) {
    if (i != m_image) return;
    clampCurrent();
    emit suggestionsChanged(i);  // (accepted or rejected ones drop out at once)
    if (m_following.count(i)) startSuggesting();
  });
}

AssistController::~AssistController() {
  // Workers read only their own copies and post to us; stop the detection loops and wait for them.
  m_cancel->store(true);
  m_detection.waitForFinished();
  for (QFuture<void>& f : m_cancelled) f.waitForFinished();
}

bool AssistController::isLoading() const { return m_detectorLoader->isLoading() || m_modelLoader->isLoading(); }

void AssistController::setDetector(std::shared_ptr<ObjectDetector> detector, DetectorLabels labels) {
  // The running loop holds its own detector and stops after the image in hand; nothing waits for it here.
  m_cancel->store(true);
  if (m_detection.isRunning()) m_cancelled.push_back(m_detection);
  m_detection = {};
  std::erase_if(m_cancelled, [](const QFuture<void>& f) { return f.isFinished(); });
  ++m_detectorGeneration;
  m_detector = std::move(detector);
  m_labels = std::move(labels);
}

void AssistController::loadDetector(const QString& model, const QString& weights, const QString& names, const QString& classMap, const QString& mapName) {
  struct Loaded {
    std::shared_ptr<ObjectDetector> detector;
    DetectorLabels labels;
  };
  m_detectorLoader->load<Loaded>(
      [model = model.toStdString(), weights = weights.toStdString(), names = names.toStdString(), classMap = classMap.toStdString(),
       mapName = mapName.toStdString()]() -> Result<Loaded> {
        DetectorOptions o;
        o.model = model;
        o.weights = weights;
        o.names = names;
        auto d = DnnDetector::load(o);
        if (!d) return d.error();
        auto labels = DetectorLabels::load((*d)->classNames(), classMap, mapName);
        if (!labels) return labels.error();
        return Loaded{std::shared_ptr<ObjectDetector>(std::move(d).value()), std::move(labels).value()};
      },
      [this, name = QFileInfo(model).fileName()](Result<Loaded> loaded) {
        if (!loaded) {
          emit failed(QString::fromStdString(loaded.error().what()));
          return;
        }
        setDetector(std::move(loaded->detector), std::move(loaded->labels));
        emit detectorLoaded(name);
      });
}

void AssistController::setSuggestionModel(const QString& weights, const QString& vectors) {
  m_weights = weights;
  if (!vectors.isEmpty()) m_vectors = vectors;
  m_modelLoader->cancel();  // the model being loaded is not the one asked for now
  if (m_modelLoader->isLoading()) m_suggesting = false;
  m_model.reset();
  m_suggestions.clear();
}

int AssistController::importProposals(const QString& path, QString* error) {
  auto ds = readDataset(path.toStdString());
  if (!ds) {
    if (error) *error = QString::fromStdString(ds.error().what());
    return -1;
  }
  std::map<std::string, int> index;
  for (int i = 0; i < m_document->imageCount(); ++i) index.emplace(m_document->image(i).id, i);
  int images = 0;
  m_document->undoStack()->beginMacro(tr("Import proposals from %1").arg(QFileInfo(path).fileName()));
  for (const SceneGraph& g : ds->images) {
    auto it = index.find(g.id);
    if (it == index.end() || g.objects.empty()) continue;
    std::vector<Proposal> proposals;
    for (const SceneObject& o : g.objects) {
      const std::string& name = ds->classes.name(o.cls);
      proposals.push_back({name, name, o.score.value_or(1.0f), o.box});
    }
    std::stable_sort(proposals.begin(), proposals.end(), [](const Proposal& a, const Proposal& b) { return a.confidence > b.confidence; });
    m_document->setProposals(it->second, std::move(proposals));
    ++images;
  }
  m_document->undoStack()->endMacro();
  clampCurrent();
  emit detected(m_image);
  if (images == 0 && error) *error = tr("%1: none of its image ids is an image of this dataset").arg(path);
  return images;
}

void AssistController::setImage(int image) {
  if (image == m_image) return;
  m_image = image;
  m_current.reset();
  clampCurrent();
  emit suggestionsChanged(image);
}

void AssistController::detect() {
  if (m_image < 0 || m_image >= m_document->imageCount()) return;
  runDetection({m_image});
}

void AssistController::detectAll() {
  std::vector<int> all(static_cast<size_t>(m_document->imageCount()));
  for (int i = 0; i < m_document->imageCount(); ++i) all[static_cast<size_t>(i)] = i;
  runDetection(all);
}

void AssistController::runDetection(const std::vector<int>& images) {
  if (!m_detector) {
    emit failed(tr("No detector: File → Open Detector… (a Darknet .cfg + .weights or an ONNX export, and its class names)"));
    return;
  }
  if (m_detection.isRunning() || images.empty()) return;
  m_cancel = std::make_shared<std::atomic<bool>>(false);
  std::vector<std::pair<int, std::string>> files;
  for (int i : images) files.emplace_back(i, m_document->imageFile(i).toStdString());
  const int generation = m_generation, detectorGeneration = m_detectorGeneration;
  m_detection = QtConcurrent::run([this, detector = m_detector, mutex = m_detectorMutex, labels = m_labels, files, cancel = m_cancel, generation,
                                   detectorGeneration] {
    int done = 0;
    for (const auto& [image, file] : files) {
      if (cancel->load()) break;
      Result<std::vector<Detection>> found = makeError("");
      if (file.empty()) {
        found = makeError("image " + std::to_string(image + 1) + ": its file is not in the images folder");
      } else if (auto bgr = readImageFile(file); !bgr) {
        found = bgr.error();
      } else {
        const std::lock_guard<std::mutex> lock(*mutex);
        found = detector->detect(*bgr);
      }
      ++done;
      // Delivered on the UI thread; our destructor waits for this loop, so `this` outlives every post.
      QMetaObject::invokeMethod(this, [this, image = image, found = std::move(found), labels, generation, detectorGeneration, done,
                                       total = static_cast<int>(files.size())] {
        if (generation != m_generation || detectorGeneration != m_detectorGeneration) return;  // another dataset or detector since
        if (!found) {
          emit failed(QString::fromStdString(found.error().what()));
        } else {
          m_document->setProposals(image, proposalsOf(*found, labels));
          if (image == m_image) clampCurrent();
          emit detected(image);
        }
        emit detectionProgress(done, total);
      }, Qt::QueuedConnection);
    }
    QMetaObject::invokeMethod(this, [this, cancelled = cancel->load(), detectorGeneration] {
      if (detectorGeneration == m_detectorGeneration) emit detectionFinished(cancelled);
    }, Qt::QueuedConnection);
  });
}

void AssistController::suggest() {
  if (m_image < 0 || m_image >= m_document->imageCount() || !m_document->ontology()) return;
  m_following[m_image] = true;
  startSuggesting();
}

void AssistController::startSuggesting() {
  if (m_suggesting) {
    m_again = true;  // after the one in hand: the image changed meanwhile
    return;
  }
  std::shared_ptr<const LoadedModel> model = m_model ? m_model : m_weights.isEmpty() ? m_runner->loadedModel() : nullptr;
  if (!model) {
    // Loaded first, as every model is (BackgroundLoader); the suggestions follow.
    m_suggesting = true;
    m_again = false;
    const QString weights = m_weights.isEmpty() ? m_runner->weightsPath() : m_weights;
    const QString vectors = m_weights.isEmpty() || m_vectors.isEmpty() ? m_runner->vectorsPath() : m_vectors;
    m_modelLoader->load<std::shared_ptr<const LoadedModel>>(
        [weights = weights.toStdString(), vectors = vectors.toStdString()] { return LoadedModel::load(weights, vectors); },
        [this, generation = m_generation](Result<std::shared_ptr<const LoadedModel>> loaded) {
          m_suggesting = false;
          if (!loaded) {
            m_following.erase(m_image);
            emit failed(QString::fromStdString(loaded.error().what()));
            emit suggestionsChanged(m_image);
            return;
          }
          m_model = *loaded;
          if (generation == m_generation && m_following.count(m_image)) startSuggesting();
          else emit suggestionsChanged(m_image);
        });
    return;
  }
  m_suggesting = true;
  m_again = false;
  const int image = m_image;
  Dataset vocabulary;
  vocabulary.classes = m_document->dataset().classes;
  vocabulary.predicates = m_document->dataset().predicates;
  auto* watcher = new QFutureWatcher<SuggestOutcome>(this);
  connect(watcher, &QFutureWatcher<SuggestOutcome>::finished, this,
          [this, watcher, image, generation = m_generation, revision = m_document->revision(image)] {
            const SuggestOutcome out = watcher->result();
            watcher->deleteLater();
            m_suggesting = false;
            if (generation != m_generation) return;
            if (!out.error.isEmpty()) {
              m_following.erase(image);
              emit failed(out.error);
            } else if (revision == m_document->revision(image)) {  // else stale: the refresh below replaces it
              m_suggestions[image] = out.suggestions;
              if (image == m_image) clampCurrent();
              emit suggestionsChanged(image);
            } else {
              m_again = true;
            }
            if (m_again && m_following.count(m_image)) startSuggesting();
          });
  watcher->setFuture(QtConcurrent::run([model, vocabulary = std::move(vocabulary), onto = m_document->ontologyPtr(), g = m_document->image(image),
                                        file = m_document->imageFile(image).toStdString(), rejected = m_document->assist(image).rejected, limit = kLimit] {
    SuggestOutcome out;
    out.model = model;
    auto scores = predictImage(*model, vocabulary, g, file);
    if (!scores) {
      out.error = QString::fromStdString(scores.error().what());
      return out;
    }
    out.suggestions = suggestTriplets(*onto, vocabulary, g, *scores, limit, rejected);
    return out;
  }));
}

std::vector<Suggestion> AssistController::suggestions() const {
  std::vector<Suggestion> out;
  auto it = m_suggestions.find(m_image);
  if (it == m_suggestions.end() || m_image < 0 || m_image >= m_document->imageCount()) return out;
  const SceneGraph& g = m_document->image(m_image);
  const int n = static_cast<int>(g.objects.size()), P = m_document->dataset().predicates.size();
  const auto& rejected = m_document->assist(m_image).rejected;
  for (const Suggestion& s : it->second) {
    const Triplet& t = s.triplet;
    if (t.s >= n || t.o >= n || t.p >= P || g.hasTriplet(t) || rejected.count(t)) continue;  // stale until the refresh lands
    out.push_back(s);
  }
  return out;
}

void AssistController::clampCurrent() {
  const int proposals = static_cast<int>(m_document->assist(m_image).proposals.size()), suggested = static_cast<int>(suggestions().size());
  std::optional<Item> before = m_current;
  if (m_current) {
    // The item that took the reviewed one's place, or the one before it at the end of a list; else the other list.
    Item& c = *m_current;
    const int size = c.kind == Item::Kind::Proposal ? proposals : suggested;
    if (c.index >= size) c.index = size - 1;
    if (c.index < 0) m_current.reset();
  }
  if (!m_current) {
    if (proposals) m_current = Item{Item::Kind::Proposal, 0};
    else if (suggested) m_current = Item{Item::Kind::Suggestion, 0};
  }
  if (before != m_current) emit currentChanged();
}

std::optional<AssistController::Item> AssistController::current() const { return m_current; }

QString AssistController::describeCurrent() const {
  if (!m_current || m_image < 0 || m_image >= m_document->imageCount()) return {};
  const auto& proposals = m_document->assist(m_image).proposals;
  const std::vector<Suggestion> suggested = suggestions();
  const int index = m_current->index;
  if (m_current->kind == Item::Kind::Proposal) {
    if (index < 0 || index >= static_cast<int>(proposals.size())) return {};
    const Proposal& p = proposals[static_cast<size_t>(index)];
    const QString name = p.className.empty() ? QString::fromStdString(p.detectorLabel) + tr(" (no class)") : QString::fromStdString(p.className);
    return tr("Proposal %1 of %2: %3? %4  ·  Enter accepts, C as another class, X rejects, Tab: next")
        .arg(index + 1)
        .arg(proposals.size())
        .arg(name)
        .arg(static_cast<double>(p.confidence), 0, 'f', 2);
  }
  if (index < 0 || index >= static_cast<int>(suggested.size())) return {};
  const Suggestion& s = suggested[static_cast<size_t>(index)];
  return tr("Suggestion %1 of %2: %3 %4 %5, score %6  ·  Enter accepts, V the other way round, X rejects, Tab: next")
      .arg(index + 1)
      .arg(suggested.size())
      .arg(m_document->objectName(m_image, s.triplet.s), m_document->predicateName(s.triplet.p), m_document->objectName(m_image, s.triplet.o))
      .arg(static_cast<double>(s.score), 0, 'f', 2);
}

CanvasReview AssistController::review() const {
  CanvasReview r;
  if (m_image < 0 || m_image >= m_document->imageCount()) return r;
  r.proposals = m_document->assist(m_image).proposals;
  for (const Suggestion& s : suggestions()) r.suggestions.push_back({s.triplet, m_document->predicateName(s.triplet.p).toStdString()});
  if (m_current) r.current = m_current->kind == Item::Kind::Proposal ? m_current->index : static_cast<int>(r.proposals.size()) + m_current->index;
  return r;
}

void AssistController::next() {
  const int proposals = static_cast<int>(m_document->assist(m_image).proposals.size()), suggested = static_cast<int>(suggestions().size());
  if (proposals + suggested == 0) return;
  int flat = !m_current ? -1 : m_current->kind == Item::Kind::Proposal ? m_current->index : proposals + m_current->index;
  flat = (flat + 1) % (proposals + suggested);
  m_current = flat < proposals ? Item{Item::Kind::Proposal, flat} : Item{Item::Kind::Suggestion, flat - proposals};
  emit currentChanged();
}

bool AssistController::acceptCurrent() {
  clampCurrent();
  if (!m_current) return false;
  const Item item = *m_current;
  if (item.kind == Item::Kind::Proposal) {
    m_document->acceptProposal(m_image, item.index);
  } else {
    const std::vector<Suggestion> s = suggestions();
    m_document->acceptSuggestions(m_image, {s.at(static_cast<size_t>(item.index)).triplet});
  }
  clampCurrent();
  return true;
}

bool AssistController::acceptCurrentAs(const QString& className) {
  clampCurrent();
  if (!m_current || m_current->kind != Item::Kind::Proposal) return false;
  m_document->acceptProposal(m_image, m_current->index, className);
  clampCurrent();
  return true;
}

std::optional<Triplet> AssistController::reversed(const Triplet& t) const {
  if (!m_document->ontology() || m_image < 0 || m_image >= m_document->imageCount()) return std::nullopt;
  return otherStatement(*m_document->ontology(), m_document->dataset().classes, m_document->dataset().predicates, m_document->image(m_image), t);
}

bool AssistController::acceptCurrentReversed() {
  clampCurrent();
  if (!m_current || m_current->kind != Item::Kind::Suggestion) return false;
  const Triplet t = suggestions().at(static_cast<size_t>(m_current->index)).triplet;
  const std::optional<Triplet> other = reversed(t);
  if (!other) return false;
  m_document->acceptSuggestions(m_image, {*other});
  clampCurrent();
  return true;
}

bool AssistController::rejectCurrent() {
  clampCurrent();
  if (!m_current) return false;
  const Item item = *m_current;
  if (item.kind == Item::Kind::Proposal) {
    m_document->rejectProposal(m_image, item.index);
  } else {
    const std::vector<Suggestion> s = suggestions();
    m_document->rejectSuggestion(m_image, s.at(static_cast<size_t>(item.index)).triplet);
  }
  clampCurrent();
  return true;
}

int AssistController::acceptProposalsAbove(float threshold) {
  const int n = m_image >= 0 ? m_document->acceptProposalsAbove(m_image, threshold) : 0;
  clampCurrent();
  return n;
}

int AssistController::acceptTopSuggestions(int n) {
  std::vector<Triplet> top;
  for (const Suggestion& s : suggestions()) {
    if (static_cast<int>(top.size()) == n) break;
    top.push_back(s.triplet);
  }
  const int added = m_image >= 0 ? m_document->acceptSuggestions(m_image, top) : 0;
  clampCurrent();
  return added;
}

}  // namespace ogsgg
