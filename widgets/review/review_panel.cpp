#include "widgets/review/review_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QPushButton>
#include <QTableView>
#include <QVBoxLayout>

#include "core/curate/dismissed_findings.h"
#include "widgets/annotate/annotation_document.h"
#include "widgets/review/review_runner.h"
#include "widgets/review/review_table_model.h"

namespace ogsgg {

ReviewPanel::ReviewPanel(AnnotationDocument* document, PredictionRunner* predictions, QWidget* parent)
    : QWidget(parent),
      m_document(document),
      m_runner(new ReviewRunner(document, predictions, this)),
      m_model(new ReviewTableModel(this)),
      m_table(new QTableView),
      m_kinds(new QComboBox),
      m_thisImage(new QCheckBox(tr("This image only"))),
      m_status(new QLabel),
      m_apply(new QPushButton(tr("Apply fix (A)"))),
      m_dismiss(new QPushButton(tr("Dismiss (X)"))),
      m_run(new QPushButton(tr("Review dataset"))),
      m_dismissed(std::make_unique<DismissedFindings>()) {
  setObjectName(QStringLiteral("reviewPanel"));
  m_table->setObjectName(QStringLiteral("reviewTable"));
  m_table->setModel(m_model);
  m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_table->setSelectionMode(QAbstractItemView::SingleSelection);
  m_table->verticalHeader()->hide();
  m_table->horizontalHeader()->setStretchLastSection(true);
  m_table->horizontalHeader()->setSectionResizeMode(ReviewTableModel::Evidence, QHeaderView::Stretch);
  m_table->setWordWrap(false);
  m_table->installEventFilter(this);
  m_kinds->setObjectName(QStringLiteral("reviewKinds"));
  m_kinds->addItem(tr("Every kind"), -1);
  for (FindingKind k : kAllFindingKinds) m_kinds->addItem(QString::fromLatin1(findingKindName(k)), static_cast<int>(k));
  m_status->setObjectName(QStringLiteral("reviewStatus"));
  m_status->setText(tr("Review dataset runs the model over every image and checks the annotation against the ontology."));
  m_status->setWordWrap(true);
  auto* top = new QHBoxLayout;
  top->addWidget(m_run);
  top->addWidget(m_kinds);
  top->addWidget(m_thisImage);
  top->addStretch(1);
  top->addWidget(m_apply);
  top->addWidget(m_dismiss);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(top);
  layout->addWidget(m_status);
  layout->addWidget(m_table, 1);
  m_refreshTimer.setSingleShot(true);
  connect(&m_refreshTimer, &QTimer::timeout, this, &ReviewPanel::refresh);
  connect(m_run, &QPushButton::clicked, this, &ReviewPanel::refresh);
  connect(m_apply, &QPushButton::clicked, this, [this] {
    QString why;
    if (!applyCurrent(&why) && !why.isEmpty()) m_status->setText(why);
  });
  connect(m_dismiss, &QPushButton::clicked, this, &ReviewPanel::dismissCurrent);
  connect(m_kinds, &QComboBox::currentIndexChanged, this, [this] { setKindFilter(m_kinds->currentData().toInt()); });
  connect(m_thisImage, &QCheckBox::toggled, this, [this](bool on) {
    m_image = on ? m_currentImage : -1;
    rebuild();
  });
  connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& i) { chooseRow(i.row()); });
  connect(m_runner, &ReviewRunner::started, this, [this] { m_status->setText(tr("Reviewing %1 images…").arg(m_document->imageCount())); });
  connect(m_runner, &ReviewRunner::failed, this, [this](const QString& message) { m_status->setText(tr("Review failed: %1").arg(message)); });
  connect(m_runner, &ReviewRunner::finished, this, [this] {
    m_applied.clear();  // this review saw the fixes: what they fixed is gone from it
    rebuild();
    emit annotateNextReady();
  });
  // After an edit the queue is stale: reviewed again once the edits pause (only once a review has run).
  connect(m_document, &AnnotationDocument::imageEdited, this, [this] {
    if (m_runner->report() && m_refreshDelay > 0) m_refreshTimer.start(m_refreshDelay);
  });
  connect(m_document, &AnnotationDocument::reset, this, [this] {
    m_runner->forget();
    m_refreshTimer.stop();
    m_applied.clear();
    m_model->setFindings({}, nullptr);
    loadDismissed();
  });
  loadDismissed();
}

ReviewPanel::~ReviewPanel() = default;

void ReviewPanel::loadDismissed() {
  m_dismissed->clear();
  const QString path = m_document->datasetPath();
  if (path.isEmpty()) return;
  const std::string file = DismissedFindings::besideDataset(path.toStdString());
  if (!QFileInfo::exists(QString::fromStdString(file))) return;
  auto read = DismissedFindings::read(file);
  if (!read) {
    m_status->setText(tr("The dismissed findings were not read (they show again): %1").arg(QString::fromStdString(read.error().what())));
    return;
  }
  *m_dismissed = std::move(read).value();
}

bool ReviewPanel::hidden(const Finding& f) const {
  return m_dismissed->contains(f, m_runner->reviewed()) || m_applied.contains(QString::fromStdString(DismissedFindings::key(f, m_runner->reviewed())));
}

void ReviewPanel::refresh() {
  m_refreshTimer.stop();
  m_runner->start();
}

std::vector<const Finding*> ReviewPanel::shown() const {
  std::vector<const Finding*> out;
  const ReviewReport* r = m_runner->report();
  if (!r) return out;
  for (const Finding& f : r->findings) {
    if (m_kind >= 0 && static_cast<int>(f.kind) != m_kind) continue;
    if (m_image >= 0 && static_cast<int>(f.image) != m_image) continue;
    if (hidden(f)) continue;
    out.push_back(&f);
  }
  return out;
}

void ReviewPanel::rebuild() {
  const int row = m_table->currentIndex().row();
  const std::vector<const Finding*> rows = shown();
  m_model->setFindings(rows, &m_runner->reviewed());
  m_table->resizeColumnToContents(ReviewTableModel::Score);
  m_table->resizeColumnToContents(ReviewTableModel::Kind);
  m_table->resizeColumnToContents(ReviewTableModel::Image);
  if (const ReviewReport* r = m_runner->report()) {
    const QString model = m_runner->modelName().isEmpty() ? tr("no model: violations, expected relations and duplicate boxes only")
                                                          : tr("model %1").arg(m_runner->modelName());
    m_status->setText(tr("%1 of %2 findings shown (%3 dismissed); %4").arg(rows.size()).arg(r->findings.size()).arg(m_dismissed->size()).arg(model));
  }
  if (!rows.empty()) m_table->selectRow(std::clamp(row, 0, static_cast<int>(rows.size()) - 1));
}

void ReviewPanel::setKindFilter(int kind) {
  m_kind = kind;
  const int at = m_kinds->findData(kind);
  if (at >= 0 && at != m_kinds->currentIndex()) m_kinds->setCurrentIndex(at);
  rebuild();
}

void ReviewPanel::setImageFilter(int image) {
  m_currentImage = image;
  if (m_thisImage->isChecked() || image < 0) {
    m_image = image;
    rebuild();
  }
}

void ReviewPanel::chooseRow(int row) {
  const Finding* f = m_model->finding(row);
  if (f) emit showFinding(static_cast<int>(f->image), f->objects);
}

bool ReviewPanel::applyCurrent(QString* why) {
  const Finding* f = m_model->finding(m_table->currentIndex().row());
  if (!f) return false;
  if (!m_document->applyFinding(*f, m_runner->reviewed(), why)) return false;
  // Handled: it leaves the queue now (the review that follows the edit gives the image's findings anew; after an
  // undo, that review shows it again).
  m_applied.insert(QString::fromStdString(DismissedFindings::key(*f, m_runner->reviewed())));
  rebuild();
  return true;
}

bool ReviewPanel::dismissCurrent() {
  const Finding* f = m_model->finding(m_table->currentIndex().row());
  if (!f) return false;
  m_dismissed->insert(*f, m_runner->reviewed());
  rebuild();
  const QString path = m_document->datasetPath();
  if (!path.isEmpty())
    if (auto saved = m_dismissed->write(DismissedFindings::besideDataset(path.toStdString())); !saved)
      m_status->setText(tr("Dismissed for this session only: %1").arg(QString::fromStdString(saved.error().what())));
  return true;
}

bool ReviewPanel::eventFilter(QObject* watched, QEvent* event) {
  // The panel's keys win over the main window's shortcuts of the same keys (A, X: accept / reject a proposal) while
  // the table has the focus: a ShortcutOverride accepted here makes the key a key press for the table.
  if (watched == m_table && (event->type() == QEvent::ShortcutOverride || event->type() == QEvent::KeyPress)) {
    auto* key = static_cast<QKeyEvent*>(event);
    const bool apply = key->key() == Qt::Key_A || key->key() == Qt::Key_Return || key->key() == Qt::Key_Enter;
    const bool dismiss = key->key() == Qt::Key_X || key->key() == Qt::Key_Delete;
    if ((apply || dismiss) && key->modifiers() == Qt::NoModifier) {
      event->accept();
      if (event->type() == QEvent::KeyPress) {
        QString why;
        if (apply && !applyCurrent(&why) && !why.isEmpty()) m_status->setText(why);
        if (dismiss) dismissCurrent();
      }
      return true;
    }
  }
  return QWidget::eventFilter(watched, event);
}

}  // namespace ogsgg
