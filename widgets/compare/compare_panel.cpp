#include "widgets/compare/compare_panel.h"

#include <set>

#include <QEvent>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QVBoxLayout>

#include "widgets/annotate/annotation_document.h"

namespace ogsgg {

ComparePanel::ComparePanel(AnnotationDocument* document, QWidget* parent)
    : QWidget(parent),
      m_document(document),
      m_status(new QLabel),
      m_list(new QListWidget),
      m_mine(new QPushButton(tr("Mine (M)"))),
      m_theirsButton(new QPushButton(tr("Theirs (T)"))),
      m_both(new QPushButton(tr("Both (B)"))),
      m_neither(new QPushButton(tr("Neither (N)"))),
      m_noOntology(std::make_unique<Ontology>()) {
  setObjectName(QStringLiteral("comparePanel"));
  m_list->setObjectName(QStringLiteral("compareList"));
  m_status->setObjectName(QStringLiteral("compareStatus"));
  m_status->setWordWrap(true);
  m_status->setText(tr("File → Compare With… opens a second annotation of these images: their differences show here, one key settles each."));
  m_list->installEventFilter(this);
  auto* top = new QHBoxLayout;
  top->addWidget(m_status, 1);
  for (QPushButton* b : {m_mine, m_theirsButton, m_both, m_neither}) top->addWidget(b);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(top);
  layout->addWidget(m_list, 1);
  connect(m_mine, &QPushButton::clicked, this, [this] { settleCurrent(SettleChoice::Mine); });
  connect(m_theirsButton, &QPushButton::clicked, this, [this] { settleCurrent(SettleChoice::Theirs); });
  connect(m_both, &QPushButton::clicked, this, [this] { settleCurrent(SettleChoice::Both); });
  connect(m_neither, &QPushButton::clicked, this, [this] { settleCurrent(SettleChoice::Neither); });
  connect(m_list, &QListWidget::currentRowChanged, this, [this] { emitCanvas(); });
  connect(m_document, &AnnotationDocument::imageEdited, this, [this](int image) {
    if (!comparing()) return;
    if (image == m_image) rebuild();
    emit agreementChanged();
  });
  connect(m_document, &AnnotationDocument::reset, this, [this] {
    m_cache.clear();
    m_cacheRevision.clear();
    m_comparer.reset();
    if (comparing()) {
      rebuild();
      emit agreementChanged();
    }
  });
  rebuild();
}

ComparePanel::~ComparePanel() = default;

QString ComparePanel::documentPath() const { return m_document->datasetPath(); }

void ComparePanel::compareWith(Dataset theirs, const QString& name) {
  m_theirs = std::move(theirs);
  m_name = name;
  m_byId.clear();
  for (size_t i = 0; i < m_theirs->images.size(); ++i) m_byId.emplace(m_theirs->images[i].id, i);
  m_cache.clear();
  m_cacheRevision.clear();
  rebuild();
  emit agreementChanged();
}

void ComparePanel::stop() {
  m_theirs.reset();
  m_cache.clear();
  m_shown.clear();
  rebuild();
  emit agreementChanged();
}

const SceneGraph* ComparePanel::theirImage(int image) const {
  if (!m_theirs || image < 0 || image >= m_document->imageCount()) return nullptr;
  auto it = m_byId.find(m_document->image(image).id);
  return it == m_byId.end() ? nullptr : &m_theirs->images[it->second];
}

const AnnotationComparison* ComparePanel::comparison(int image) {
  const SceneGraph* their = theirImage(image);
  if (!their) return nullptr;
  const Ontology* onto = m_document->ontology() ? m_document->ontology() : m_noOntology.get();
  if (!m_comparer || m_comparerOntology != onto) {
    m_comparer = std::make_unique<AnnotationComparer>(*onto, m_document->semantics());
    m_comparerOntology = onto;
    m_cache.clear();
  }
  const size_t n = static_cast<size_t>(m_document->imageCount());
  if (m_cache.size() != n) m_cache.assign(n, std::nullopt), m_cacheRevision.assign(n, -1);
  const size_t i = static_cast<size_t>(image);
  if (!m_cache[i] || m_cacheRevision[i] != m_document->revision(image)) {
    const Dataset& mine = m_document->dataset();
    m_cache[i] = m_comparer->compare(m_document->image(image), mine.classes, mine.predicates, *their, m_theirs->classes, m_theirs->predicates);
    m_cacheRevision[i] = m_document->revision(image);
  }
  return &*m_cache[i];
}

std::vector<double> ComparePanel::agreement() const {
  std::vector<double> out(static_cast<size_t>(m_document->imageCount()), -1.0);
  if (!m_theirs) return out;
  auto* self = const_cast<ComparePanel*>(this);  // the cache fills on demand
  for (int i = 0; i < m_document->imageCount(); ++i)
    if (const AnnotationComparison* c = self->comparison(i)) out[static_cast<size_t>(i)] = c->score();
  return out;
}

void ComparePanel::setImage(int image) {
  m_image = image;
  rebuild();
}

void ComparePanel::rebuild() {
  const int row = m_list->currentRow();
  m_list->clear();
  m_shown.clear();
  for (QPushButton* b : {m_mine, m_theirsButton, m_both, m_neither}) b->setEnabled(false);
  if (!m_theirs) {
    emitCanvas();
    return;
  }
  const AnnotationComparison* c = comparison(m_image);
  if (!c) {
    m_status->setText(tr("Compared with %1: they have no annotation of this image.").arg(m_name));
    emitCanvas();
    return;
  }
  const std::set<std::string>& settled = m_document->assist(m_image).settled;
  for (const ImageDifference& d : c->differences)
    if (!settled.count(d.key)) m_shown.push_back(d);
  for (const ImageDifference& d : m_shown)
    m_list->addItem(QStringLiteral("%1 — %2").arg(QString::fromLatin1(differenceKindName(d.kind)), QString::fromStdString(d.text)));
  m_status->setText(tr("Compared with %1: %2 to settle here (%3 settled); box F1 %4, triplet F1 %5")
                        .arg(m_name)
                        .arg(m_shown.size())
                        .arg(c->differences.size() - m_shown.size())
                        .arg(c->boxF1, 0, 'f', 2)
                        .arg(c->tripletF1, 0, 'f', 2));
  for (QPushButton* b : {m_mine, m_theirsButton, m_both, m_neither}) b->setEnabled(!m_shown.empty());
  if (!m_shown.empty()) m_list->setCurrentRow(std::clamp(row, 0, static_cast<int>(m_shown.size()) - 1));
  emitCanvas();
}

void ComparePanel::emitCanvas() {
  CanvasComparison canvas;
  canvas.image = m_image;
  const SceneGraph* their = theirImage(m_image);
  const int current = m_list->currentRow();
  for (size_t k = 0; their && k < m_shown.size(); ++k) {
    const ImageDifference& d = m_shown[k];
    const bool now = static_cast<int>(k) == current;
    using K = ImageDifference::Kind;
    if (d.kind == K::BoxOnlyMine) canvas.mineOnly.push_back(d.mine);
    if (d.kind == K::BoxOnlyTheirs || d.kind == K::ClassDiffers) {
      const SceneObject& o = their->objects.at(static_cast<size_t>(d.theirs));
      canvas.theirs.push_back({o.box, "theirs: " + m_theirs->classes.name(o.cls), now});
    }
    for (const Triplet& t : d.theirsOnMine) canvas.edges.push_back({t, "theirs: " + m_theirs->predicates.name(t.p), now});
  }
  emit comparisonChanged(canvas);
}

bool ComparePanel::settleCurrent(SettleChoice choice) {
  const int row = m_list->currentRow();
  const SceneGraph* their = theirImage(m_image);
  if (row < 0 || static_cast<size_t>(row) >= m_shown.size() || !their) return false;
  const ImageDifference d = m_shown[static_cast<size_t>(row)];
  // What the decision leaves behind is decided with it: "neither" on differing predicates leaves theirs, which would
  // come back as "only theirs". The differences the settled image has that this one has not are settled too.
  const AnnotationComparison* before = comparison(m_image);
  std::set<std::string> had;
  for (const ImageDifference& x : before->differences) had.insert(x.key);
  Vocabulary classes = m_document->dataset().classes, predicates = m_document->dataset().predicates;
  const SceneGraph after = ogsgg::settleDifference(m_document->image(m_image), classes, predicates, *their, m_theirs->classes, m_theirs->predicates, d, choice);
  std::vector<std::string> left;
  for (const ImageDifference& x : m_comparer->compare(after, classes, predicates, *their, m_theirs->classes, m_theirs->predicates).differences)
    if (!had.count(x.key)) left.push_back(x.key);
  m_document->settleDifference(m_image, d, choice, *their, *m_theirs, left);  // imageEdited rebuilds the list
  return true;
}

bool ComparePanel::eventFilter(QObject* watched, QEvent* event) {
  // M, T, B, N settle while the list has the focus; they win over the main window's shortcuts of the same keys.
  if (watched == m_list && (event->type() == QEvent::ShortcutOverride || event->type() == QEvent::KeyPress)) {
    auto* key = static_cast<QKeyEvent*>(event);
    std::optional<SettleChoice> choice;
    if (key->modifiers() == Qt::NoModifier) {
      if (key->key() == Qt::Key_M) choice = SettleChoice::Mine;
      if (key->key() == Qt::Key_T) choice = SettleChoice::Theirs;
      if (key->key() == Qt::Key_B) choice = SettleChoice::Both;
      if (key->key() == Qt::Key_N) choice = SettleChoice::Neither;
    }
    if (choice) {
      event->accept();
      if (event->type() == QEvent::KeyPress) settleCurrent(*choice);
      return true;
    }
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace ogsgg
