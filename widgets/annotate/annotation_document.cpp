#include "widgets/annotate/annotation_document.h"

#include <algorithm>
#include <optional>
#include <set>

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QImageReader>
#include <QMap>

#include "core/ontology/scene_binding.h"
#include "core/scene/image_files.h"
#include "core/util/text.h"
#include "core/scene/formats/dataset_format.h"
#include "core/scene/formats/ogsgg_json.h"
#include "widgets/annotate/edit_command.h"

namespace ogsgg {
namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }
std::string ss(const QString& s) { return s.toStdString(); }
QString autosaveNames(const QString& datasetPath) { return datasetPath + QStringLiteral(".autosave-names.json"); }

}  // namespace

AnnotationDocument::AnnotationDocument(QObject* parent) : QObject(parent) {
  m_autosaveTimer.setSingleShot(true);
  m_autosaveTimer.setInterval(m_autosaveDelay);
  connect(&m_autosaveTimer, &QTimer::timeout, this, &AnnotationDocument::writeAutosave);
  connect(&m_undo, &QUndoStack::indexChanged, this, [this] { m_autosaveTimer.start(); });
}

AnnotationDocument::~AnnotationDocument() {
  // ~QUndoStack clears itself and emits indexChanged and cleanChanged: by then m_autosaveTimer (declared
  // later) is gone, and a receiver that owns this document (the main window, whose QWidget destructor is
  // deleting its children) is half destroyed. No receiver of any kind hears those signals.
  QObject::disconnect(&m_undo, nullptr, nullptr, nullptr);
}

bool AnnotationDocument::open(const QString& datasetPath, const QString& imagesDir, QString* error, bool useAutosave, const QString& annotator) {
  Result<Dataset> ds = makeError("");
  const bool recover = useAutosave && QFileInfo::exists(autosavePath(datasetPath));
  if (recover) {
    ds = readOgsggJson(ss(autosavePath(datasetPath)), ss(autosaveNames(datasetPath)));
  } else {
    DatasetReadOptions options;
    options.annotator = ss(annotator);
    ds = readDataset(ss(datasetPath), options);
  }
  if (!ds) {
    if (error) *error = qs(ds.error().what());
    return false;
  }
  m_undo.clear();
  m_assist.clear();
  m_dataset = std::move(ds).value();
  const DatasetFormat* format = datasetFormatFor(ss(datasetPath));
  m_format = format && (format->name() == "ogsgg-json" || format->name() == "sgg-coco") ? format->name() : "";
  m_path = datasetPath;
  m_namesPath = qs(defaultNamesPath(ss(datasetPath)));
  m_imagesDir = imagesDir;
  rebind();
  revalidateAll();
  if (recover) m_undo.resetClean();  // the recovered edits are not in the dataset file yet
  ++m_generation;
  m_revisions.assign(m_dataset.images.size(), 0);
  emit reset();
  return true;
}

bool AnnotationDocument::openImageFolder(const QString& dir, QString* error, QStringList* skipped) {
  QStringList files = QDir(dir).entryList(QDir::Files);
  files.erase(std::remove_if(files.begin(), files.end(), [](const QString& f) { return !isImageFileName(f.toStdString()); }),
              files.end());
  if (files.isEmpty()) {
    if (error) *error = tr("%1: no PNG, JPEG, BMP or TIFF images in this folder").arg(dir);
    return false;
  }
  std::sort(files.begin(), files.end(), [](const QString& a, const QString& b) { return naturalLess(ss(a), ss(b)); });
  Dataset ds;
  QStringList unreadable;
  QMap<QString, QString> idOf;  // an image's id is its file name without the extension: one file per id
  for (const QString& f : files) {
    const QString id = QFileInfo(f).completeBaseName();
    if (idOf.contains(id)) {
      unreadable << tr("%1: has the image id \"%2\" of %3 too (rename one)").arg(f, id, idOf.value(id));
      continue;
    }
    QImageReader reader(QDir(dir).filePath(f));
    const QSize size = reader.size();
    if (!size.isValid()) {  // one bad file never blocks the folder: it is listed, the rest opens
      unreadable << tr("%1: cannot be read as an image (%2)").arg(f, reader.errorString());
      continue;
    }
    idOf.insert(id, f);
    SceneGraph g;
    g.id = ss(id);
    g.width = size.width();
    g.height = size.height();
    ds.images.push_back(std::move(g));
  }
  if (skipped) *skipped = unreadable;
  if (ds.images.empty()) {
    if (error) *error = tr("%1: none of its %2 image files can be read: %3").arg(dir).arg(files.size()).arg(unreadable.join(QStringLiteral("; ")));
    return false;
  }
  if (m_ontology) {
    for (const ObjectProperty& p : m_ontology->properties()) ds.predicates.add(p.label);  // the evaluation needs every predicate
  }
  m_undo.clear();
  m_assist.clear();
  m_dataset = std::move(ds);
  m_path = QDir(dir).filePath(QStringLiteral("annotations.json"));
  m_format = "ogsgg-json";
  m_namesPath.clear();
  m_imagesDir = dir;
  rebind();
  revalidateAll();
  ++m_generation;
  m_revisions.assign(m_dataset.images.size(), 0);
  emit reset();
  return true;
}

void AnnotationDocument::setOntology(std::shared_ptr<const Ontology> ontology) {
  m_ontology = std::move(ontology);
  rebind();
  revalidateAll();
  ++m_generation;
  m_revisions.assign(m_dataset.images.size(), 0);
  emit reset();
}

void AnnotationDocument::setSemantics(Semantics semantics) {
  if (semantics == m_semantics) return;
  m_semantics = semantics;
  rebind();
  revalidateAll();
  emit semanticsChanged();
}

int AnnotationDocument::missingImageFiles() const {
  int missing = 0;
  for (int i = 0; i < imageCount(); ++i)
    if (imageFile(i).isEmpty()) ++missing;
  return missing;
}

QString AnnotationDocument::imageFile(int i) const {
  auto file = findImage(ss(m_imagesDir), image(i).id);
  return file ? qs(*file) : QString();
}

void AnnotationDocument::rebind() {
  if (!m_ontology) {
    m_reasoner.reset();
    return;
  }
  m_reasoner = std::make_unique<Reasoner>(*m_ontology, SceneBinding::bind(*m_ontology, m_dataset.classes, m_dataset.predicates), m_semantics);
}

void AnnotationDocument::revalidate(int i) {
  m_violations.resize(m_dataset.images.size());
  m_violations[static_cast<size_t>(i)] = m_reasoner ? m_reasoner->violations(image(i)) : std::vector<Violation>{};
}

void AnnotationDocument::revalidateAll() {
  m_violations.assign(m_dataset.images.size(), {});
  for (int i = 0; i < imageCount(); ++i) revalidate(i);
  emit violationsChanged();
}

void AnnotationDocument::pushEdit(int i, Draft after, const QString& text, qint64 mergeId) {
  if (!m_annotator.isEmpty())
    after.image.provenance = {m_annotator.toStdString(), QDateTime::currentDateTimeUtc().toString(Qt::ISODate).toStdString()};
  m_undo.push(new ImageEditCommand(this, i, {image(i), m_dataset.classes, m_dataset.predicates, assist(i)},
                                   {std::move(after.image), std::move(after.classes), std::move(after.predicates), std::move(after.assist)}, text,
                                   mergeId));
}

void AnnotationDocument::apply(int i, const ImageEditCommand::State& state) {
  const bool vocabulary = !(state.classes == m_dataset.classes) || !(state.predicates == m_dataset.predicates);
  m_dataset.images.at(static_cast<size_t>(i)) = state.image;
  m_revisions.resize(m_dataset.images.size());
  ++m_revisions[static_cast<size_t>(i)];
  m_assist.resize(m_dataset.images.size());
  m_assist[static_cast<size_t>(i)] = state.assist;
  if (vocabulary) {
    m_dataset.classes = state.classes;
    m_dataset.predicates = state.predicates;
    rebind();
    revalidateAll();
  } else {
    revalidate(i);
  }
  emit imageEdited(i);
  emit violationsChanged();
}

int AnnotationDocument::addObject(int i, const QString& className, const Box& box) {
  Draft d = draft(i);
  d.image.objects.push_back({d.classId(className), box});
  const int index = static_cast<int>(d.image.objects.size()) - 1;
  pushEdit(i, std::move(d), tr("Add %1").arg(className));
  return index;
}

namespace {

/** The rejected suggestions once `object` is gone: its own dropped, the later objects' indices one down. */
std::set<Triplet> withoutObject(const std::set<Triplet>& rejected, int object) {
  std::set<Triplet> out;
  for (Triplet t : rejected) {
    if (t.s == object || t.o == object) continue;
    if (t.s > object) --t.s;
    if (t.o > object) --t.o;
    out.insert(t);
  }
  return out;
}

}  // namespace

void AnnotationDocument::removeObject(int i, int object) {
  const QString name = objectName(i, object);
  Draft d = draft(i);
  d.image.removeObject(object);
  d.assist.rejected = withoutObject(d.assist.rejected, object);
  pushEdit(i, std::move(d), tr("Delete %1").arg(name));
}

void AnnotationDocument::setBox(int i, int object, const Box& box, bool merge) {
  Draft d = draft(i);
  if (d.image.objects.at(static_cast<size_t>(object)).box == box) return;
  d.image.objects[static_cast<size_t>(object)].box = box;
  pushEdit(i, std::move(d), tr("Move %1").arg(objectName(i, object)), merge ? (static_cast<qint64>(i) << 32) + object : qint64{-1});
}

void AnnotationDocument::setObjectClass(int i, int object, const QString& className) {
  Draft d = draft(i);
  const QString before = objectName(i, object);
  d.image.objects.at(static_cast<size_t>(object)).cls = d.classId(className);
  pushEdit(i, std::move(d), tr("%1 is a %2").arg(before, className));
}

bool AnnotationDocument::addTriplet(int i, int subject, const QString& predicate, int object) {
  Draft d = draft(i);
  if (subject == object || !d.image.addTriplet({subject, d.predicateId(predicate), object})) return false;
  pushEdit(i, std::move(d), tr("%1 %2 %3").arg(objectName(i, subject), predicate, objectName(i, object)));
  return true;
}

void AnnotationDocument::removeTriplet(int i, int t) {
  Draft d = draft(i);
  const Triplet gone = d.image.triplets.at(static_cast<size_t>(t));
  d.image.triplets.erase(d.image.triplets.begin() + t);
  pushEdit(i, std::move(d), tr("Delete %1 %2 %3").arg(objectName(i, gone.s), predicateName(gone.p), objectName(i, gone.o)));
}

void AnnotationDocument::setTripletPredicate(int i, int t, const QString& predicate) {
  Draft d = draft(i);
  d.image.triplets.at(static_cast<size_t>(t)).p = d.predicateId(predicate);
  pushEdit(i, std::move(d), tr("Change predicate to %1").arg(predicate));
}

void AnnotationDocument::settleDifference(int image, const ImageDifference& difference, SettleChoice choice, const SceneGraph& theirs, const Dataset& theirDataset,
                                          const std::vector<std::string>& alsoSettled) {
  Draft d = draft(image);
  const size_t objects = d.image.objects.size();
  d.image = ogsgg::settleDifference(d.image, d.classes, d.predicates, theirs, theirDataset.classes, theirDataset.predicates, difference, choice);
  if (d.image.objects.size() < objects && difference.mine >= 0) d.assist.rejected = withoutObject(d.assist.rejected, difference.mine);
  d.assist.settled.insert(difference.key);
  d.assist.settled.insert(alsoSettled.begin(), alsoSettled.end());
  static const char* const words[] = {"mine", "theirs", "both", "neither"};
  pushEdit(image, std::move(d), tr("Settle %1 (%2)").arg(QString::fromLatin1(differenceKindName(difference.kind)), QLatin1String(words[static_cast<int>(choice)])));
}

bool AnnotationDocument::applyFinding(const Finding& f, const Dataset& reviewed, QString* why) {
  auto fail = [&](const QString& reason) {
    if (why) *why = reason;
    return false;
  };
  const int i = static_cast<int>(f.image);
  if (i < 0 || i >= imageCount() || f.image >= reviewed.images.size() || image(i).id != reviewed.images[f.image].id)
    return fail(tr("the dataset has changed since the review"));
  const SceneGraph& was = reviewed.images[f.image];
  const SceneGraph& now = image(i);
  if (now.objects.size() != was.objects.size()) return fail(tr("the image's boxes have changed since the review"));
  for (size_t k = 0; k < now.objects.size(); ++k)
    if (className(now.objects[k].cls).toStdString() != reviewed.classes.name(was.objects[k].cls))
      return fail(tr("the image's boxes have changed since the review"));
  const auto name = [&](int p) { return qs(reviewed.predicates.name(p)); };
  const FindingFix& fix = f.fix;
  switch (fix.kind) {
    case FindingFix::Kind::None: return fail(tr("this finding suggests no change"));
    case FindingFix::Kind::SetPredicate:
    case FindingFix::Kind::Reverse: {
      if (!f.triplet) return fail(tr("this finding suggests no change"));
      const auto at = std::find_if(now.triplets.begin(), now.triplets.end(), [&](const Triplet& t) {
        return t.s == f.triplet->s && t.o == f.triplet->o && predicateName(t.p) == name(f.triplet->p);
      });
      if (at == now.triplets.end()) return fail(tr("the triplet is no longer annotated"));
      Draft d = draft(i);
      const Triplet fixed{fix.triplet.s, d.predicateId(name(fix.triplet.p)), fix.triplet.o};
      if (std::find(d.image.triplets.begin(), d.image.triplets.end(), fixed) != d.image.triplets.end())
        d.image.triplets.erase(d.image.triplets.begin() + (at - now.triplets.begin()));  // already there: the wrong one goes
      else
        d.image.triplets[static_cast<size_t>(at - now.triplets.begin())] = fixed;
      pushEdit(i, std::move(d),
               fix.kind == FindingFix::Kind::Reverse
                   ? tr("Review: reverse to %1 %2 %3").arg(objectName(i, fixed.s), name(fix.triplet.p), objectName(i, fixed.o))
                   : tr("Review: %1 %2 %3").arg(objectName(i, fixed.s), name(fix.triplet.p), objectName(i, fixed.o)));
      return true;
    }
    case FindingFix::Kind::AddTriplet:
      if (!addTriplet(i, fix.triplet.s, name(fix.triplet.p), fix.triplet.o)) return fail(tr("the triplet is annotated already"));
      return true;
    case FindingFix::Kind::DeleteObject:
      if (fix.object < 0 || fix.object >= static_cast<int>(now.objects.size())) return fail(tr("the box is gone"));
      removeObject(i, fix.object);
      return true;
    case FindingFix::Kind::SetClass:
      if (fix.object < 0 || fix.object >= static_cast<int>(now.objects.size())) return fail(tr("the box is gone"));
      setObjectClass(i, fix.object, qs(fix.className));
      return true;
  }
  return fail(tr("this finding suggests no change"));
}

const ImageAssist& AnnotationDocument::assist(int i) const {
  static const ImageAssist none;
  return i >= 0 && static_cast<size_t>(i) < m_assist.size() ? m_assist[static_cast<size_t>(i)] : none;
}

void AnnotationDocument::setProposals(int i, std::vector<Proposal> proposals) {
  Draft d = draft(i);
  if (d.assist.proposals == proposals) return;
  const size_t n = proposals.size();
  d.assist.proposals = std::move(proposals);
  pushEdit(i, std::move(d), tr("Detect objects (%1 proposals)").arg(n));
}

int AnnotationDocument::acceptProposal(int i, int proposal, const QString& className) {
  Draft d = draft(i);
  const Proposal p = d.assist.proposals.at(static_cast<size_t>(proposal));
  const QString cls = !className.isEmpty() ? className : qs(p.className.empty() ? p.detectorLabel : p.className);
  d.image.objects.push_back({d.classId(cls), p.box});
  d.assist.proposals.erase(d.assist.proposals.begin() + proposal);
  const int index = static_cast<int>(d.image.objects.size()) - 1;
  pushEdit(i, std::move(d), tr("Accept %1 (%2)").arg(cls).arg(static_cast<double>(p.confidence), 0, 'f', 2));
  return index;
}

void AnnotationDocument::rejectProposal(int i, int proposal) {
  Draft d = draft(i);
  const Proposal p = d.assist.proposals.at(static_cast<size_t>(proposal));
  d.assist.proposals.erase(d.assist.proposals.begin() + proposal);
  pushEdit(i, std::move(d), tr("Reject proposal %1").arg(qs(p.className.empty() ? p.detectorLabel : p.className)));
}

int AnnotationDocument::acceptProposalsAbove(int i, float threshold) {
  Draft d = draft(i);
  std::vector<Proposal> kept;
  int accepted = 0;
  for (const Proposal& p : d.assist.proposals) {
    if (p.confidence < threshold) {
      kept.push_back(p);
      continue;
    }
    d.image.objects.push_back({d.classId(qs(p.className.empty() ? p.detectorLabel : p.className)), p.box});
    ++accepted;
  }
  if (!accepted) return 0;
  d.assist.proposals = std::move(kept);
  pushEdit(i, std::move(d), tr("Accept %1 proposals ≥ %2").arg(accepted).arg(static_cast<double>(threshold), 0, 'f', 2));
  return accepted;
}

int AnnotationDocument::acceptSuggestions(int i, const std::vector<Triplet>& triplets) {
  Draft d = draft(i);
  const int n = static_cast<int>(d.image.objects.size());
  int added = 0;
  for (const Triplet& t : triplets)
    if (t.s >= 0 && t.s < n && t.o >= 0 && t.o < n && t.s != t.o && t.p >= 0 && t.p < d.predicates.size() && d.image.addTriplet(t)) ++added;
  if (!added) return 0;
  pushEdit(i, std::move(d), added == 1 ? tr("Accept %1 %2 %3").arg(objectName(i, triplets.front().s), predicateName(triplets.front().p), objectName(i, triplets.front().o))
                                       : tr("Accept %1 suggested triplets").arg(added));
  return added;
}

void AnnotationDocument::rejectSuggestion(int i, const Triplet& t) {
  Draft d = draft(i);
  if (!d.assist.rejected.insert(t).second) return;
  pushEdit(i, std::move(d), tr("Reject %1 %2 %3").arg(objectName(i, t.s), predicateName(t.p), objectName(i, t.o)));
}

QString AnnotationDocument::className(int cls) const {
  return cls >= 0 && cls < m_dataset.classes.size() ? qs(m_dataset.classes.name(cls)) : tr("(no class)");
}
QString AnnotationDocument::predicateName(int p) const {
  return p >= 0 && p < m_dataset.predicates.size() ? qs(m_dataset.predicates.name(p)) : tr("(no predicate)");
}

QString AnnotationDocument::objectName(int i, int object) const { return qs(objectLabel(m_dataset.classes, image(i), object)); }

const std::vector<Violation>& AnnotationDocument::violations(int i) const {
  static const std::vector<Violation> none;
  return i >= 0 && static_cast<size_t>(i) < m_violations.size() ? m_violations[static_cast<size_t>(i)] : none;
}

int AnnotationDocument::totalViolations() const {
  int n = 0;
  for (const auto& v : m_violations) n += static_cast<int>(v.size());
  return n;
}

int AnnotationDocument::imagesWithViolations() const {
  return static_cast<int>(std::count_if(m_violations.begin(), m_violations.end(), [](const auto& v) { return !v.empty(); }));
}

int AnnotationDocument::annotatedImages() const {
  return static_cast<int>(std::count_if(m_dataset.images.begin(), m_dataset.images.end(), [](const SceneGraph& g) { return !g.triplets.empty(); }));
}

std::vector<Implication> AnnotationDocument::implied(int i) const {
  std::vector<Implication> out;
  if (m_reasoner) m_reasoner->closure(image(i), {}, &out);
  return out;
}

std::vector<PairPredicate> AnnotationDocument::predicateOptions(int i, int subject, int object) const {
  if (m_ontology) return pairPredicates(*m_ontology, m_dataset.classes, m_dataset.predicates, image(i), subject, object, m_semantics);
  std::vector<PairPredicate> out;
  for (const std::string& p : m_dataset.predicates.names()) out.push_back({p, true, {}, {}});
  return out;
}

std::vector<std::pair<QString, QString>> AnnotationDocument::classOptions() const {
  std::vector<std::pair<QString, QString>> out;
  if (m_ontology)
    for (int c : m_ontology->declaredClasses()) out.emplace_back(qs(m_ontology->cls(c).label), qs(m_ontology->hierarchyPath(c)));
  else
    for (const std::string& c : m_dataset.classes.names()) out.emplace_back(qs(c), qs(c));
  return out;
}

bool AnnotationDocument::save(QString* error) { return saveAs(m_path, error); }

bool AnnotationDocument::saveAs(const QString& path, QString* error) {
  // In the format the dataset came in when that is one Save writes (og-sgg JSON, SGG-Benchmark COCO), else og-sgg
  // JSON; never over a file of another format (an .h5, a TERESA labels.txt). Written atomically (a temporary file
  // renamed over the old one).
  if (m_format.empty() && path == m_path) {
    if (error) *error = tr("%1 was read from a format this studio does not write over; save it with Save As (og-sgg JSON)").arg(path);
    return false;
  }
  const bool coco = m_format == "sgg-coco" && path.endsWith(QStringLiteral(".json"));
  const QString names = path == m_path && !m_namesPath.isEmpty() ? m_namesPath : qs(namesPathFor(ss(path)));
  if (auto st = coco ? writeDataset(m_dataset, ss(path), "sgg-coco") : writeOgsggJson(m_dataset, ss(path), ss(names)); !st) {
    if (error) *error = qs(st.error().what());
    return false;
  }
  if (!coco) m_format = "ogsgg-json";
  discardAutosave();
  m_path = path;
  m_namesPath = names;
  m_undo.setClean();
  m_autosaveTimer.stop();
  m_autosaveTimer.setInterval(m_autosaveDelay);
  if (!m_autosaveError.isEmpty()) {
    m_autosaveError.clear();
    emit autosaveChanged();
  }
  return true;
}

bool AnnotationDocument::exportDataset(const QString& path, const std::string& format, QString* error) const {
  // A Label Studio labelling config offers the ontology's classes and predicates, not only those used so far.
  std::optional<Dataset> widened;
  if (m_ontology && format == "label-studio") {
    widened = m_dataset;
    SceneBinding::addOntologyNames(*m_ontology, widened->classes, widened->predicates);
  }
  if (auto st = writeDataset(widened ? *widened : m_dataset, ss(path), format); !st) {
    if (error) *error = qs(st.error().what());
    return false;
  }
  return true;
}

bool AnnotationDocument::exportTeresa(const QString& dir, QString* error) const {
  if (auto st = writeDataset(m_dataset, ss(dir), "teresa"); !st) {
    if (error) *error = qs(st.error().what());
    return false;
  }
  return true;
}

QString AnnotationDocument::autosavePath(const QString& datasetPath) { return datasetPath + QStringLiteral(".autosave.json"); }

bool AnnotationDocument::hasNewerAutosave(const QString& datasetPath) {
  const QFileInfo autosave(autosavePath(datasetPath)), dataset(datasetPath);
  return autosave.exists() && (!dataset.exists() || autosave.lastModified() >= dataset.lastModified());
}

bool AnnotationDocument::writeAutosave() {
  if (m_path.isEmpty() || !isModified()) return true;
  const Status written = writeOgsggJson(m_dataset, ss(autosavePath(m_path)), ss(autosaveNames(m_path)));
  const QString error = written ? QString() : tr("Autosave failed (your edits are not protected against a crash; retrying): %1").arg(qs(written.error().what()));
  if (!written) {
    m_autosaveTimer.setInterval(kAutosaveRetryMs);
    m_autosaveTimer.start();
  } else {
    m_autosaveTimer.setInterval(m_autosaveDelay);
  }
  if (error != m_autosaveError) {
    m_autosaveError = error;
    emit autosaveChanged();
  }
  return bool(written);
}

void AnnotationDocument::discardAutosave() {
  if (m_path.isEmpty()) return;
  QFile::remove(autosavePath(m_path));
  QFile::remove(autosaveNames(m_path));
}

}  // namespace ogsgg
