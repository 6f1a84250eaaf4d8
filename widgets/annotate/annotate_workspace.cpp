#include "widgets/annotate/annotate_workspace.h"

#include <utility>

#include <QHeaderView>
#include <QSignalBlocker>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QMessageBox>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QSplitter>
#include <QTableView>
#include <QVBoxLayout>

#include "widgets/annotate/annotation_canvas.h"
#include "widgets/annotate/annotation_document.h"
#include "widgets/annotate/annotation_models.h"
#include "widgets/annotate/choice_popup.h"

namespace ogsgg {
namespace {

QWidget* titled(const QString& title, QWidget* body, QWidget* below = nullptr) {
  auto* box = new QWidget;
  auto* layout = new QVBoxLayout(box);
  layout->setContentsMargins(4, 4, 4, 4);
  auto* heading = new QLabel(title);
  heading->setStyleSheet(QStringLiteral("font-weight:bold;"));
  layout->addWidget(heading);
  layout->addWidget(body, 1);
  if (below) layout->addWidget(below);
  return box;
}

}  // namespace

AnnotateWorkspace::AnnotateWorkspace(AnnotationDocument* document, QWidget* parent)
    : QWidget(parent), m_document(document), m_canvas(new AnnotationCanvas), m_filter(new QLineEdit), m_imageList(new QListView),
      m_imageProxy(new QSortFilterProxyModel(this)), m_progress(new QLabel), m_triplets(new QTableView), m_violations(new QListView),
      m_datasetCount(new QLabel), m_hint(new QLabel), m_classPicker(new ChoicePopup(tr("Class of the new box"), this)),
      m_predicatePicker(new ChoicePopup(tr("Predicate"), this)), m_imageModel(new ImageListModel(document, this)),
      m_tripletModel(new TripletTableModel(document, this)), m_violationModel(new ViolationListModel(document, this)), m_objects(new QListView),
      m_objectModel(new ObjectListModel(document, this)), m_reviewLine(new QLabel) {
  m_canvas->setDocument(document);
  m_classPicker->setDetailSearchable(true);  // "furniture" finds chair, table, ...
  m_imageProxy->setSourceModel(m_imageModel);
  m_imageProxy->setFilterCaseSensitivity(Qt::CaseInsensitive);
  m_imageList->setModel(m_imageProxy);
  m_imageList->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_filter->setPlaceholderText(tr("Filter images (id, \"violations\", \"not started\")"));
  m_filter->setToolTip(tr("Show only the images whose id or state (\"has violations\", \"annotated\", \"not started\", \"has proposals\") "
                          "contains this text. The image shown stays until you pick another."));
  m_imageProxy->setFilterRole(ImageListModel::FilterRole);
  connect(m_filter, &QLineEdit::textChanged, this, &AnnotateWorkspace::applyImageFilter);
  connect(m_imageList->selectionModel(), &QItemSelectionModel::currentChanged, this, [this](const QModelIndex& current) {
    if (current.isValid() && !m_filtering) setImage(m_imageProxy->mapToSource(current).row());
  });

  m_objects->setModel(m_objectModel);
  m_objects->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_objects->setObjectName(QStringLiteral("objectList"));
  m_objects->setToolTip(tr("The image's objects: select one to select its box (in relation mode: to pick it as subject or object), "
                           "even one covered by others"));
  connect(m_objects, &QListView::clicked, this, [this](const QModelIndex& index) {
    if (!index.isValid()) return;
    if (m_canvas->mode() == AnnotationCanvas::Mode::Relation) m_canvas->pickForRelation(index.row());
    else m_canvas->selectObject(index.row());
  });
  connect(m_canvas, &AnnotationCanvas::objectSelected, this, [this](int object) {
    const QSignalBlocker quiet(m_objects->selectionModel());
    if (object < 0) m_objects->selectionModel()->clear();
    else m_objects->setCurrentIndex(m_objectModel->index(object));
    m_objects->viewport()->update();
  });
  m_reviewLine->setObjectName(QStringLiteral("reviewLine"));
  m_reviewLine->setStyleSheet(QStringLiteral("background:#efe3ff; color:#3c1a6e; padding:3px; font-weight:bold;"));
  m_reviewLine->setWordWrap(true);
  m_reviewLine->hide();

  m_triplets->setModel(m_tripletModel);
  m_triplets->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_triplets->setSelectionMode(QAbstractItemView::SingleSelection);
  m_triplets->horizontalHeader()->setStretchLastSection(true);
  m_triplets->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  m_triplets->verticalHeader()->hide();
  m_triplets->setToolTip(tr("The image's triplets; select one to see its boxes, double-click to change its predicate, Delete removes it"));
  connect(m_triplets->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this](const QModelIndex& current) {
    if (!current.isValid() || m_image < 0) return;
    const Triplet& t = m_document->image(m_image).triplets.at(static_cast<size_t>(current.row()));
    m_canvas->highlight({t.s, t.o});
  });
  connect(m_triplets, &QTableView::doubleClicked, this, [this](const QModelIndex& index) { editTriplet(index.row()); });
  // Selecting a box selects its first triplet in the table.
  connect(m_canvas, &AnnotationCanvas::objectSelected, this, [this](int object) {
    if (m_image < 0 || object < 0) return;
    const auto& triplets = m_document->image(m_image).triplets;
    for (size_t r = 0; r < triplets.size(); ++r)
      if (triplets[r].s == object || triplets[r].o == object) {
        const QSignalBlocker quiet(m_triplets->selectionModel());
        m_triplets->selectRow(static_cast<int>(r));
        return;
      }
  });
  m_violations->setModel(m_violationModel);
  m_violations->setWordWrap(true);
  m_violations->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_violations->setToolTip(tr("Every axiom the image's annotations violate; click one to see its objects"));
  connect(m_violations, &QListView::clicked, this, [this](const QModelIndex& index) { showViolation(index.row()); });

  m_hint->setStyleSheet(QStringLiteral("color:#555; padding:2px;"));
  auto* left = titled(tr("Images"), m_imageList, m_progress);
  static_cast<QVBoxLayout*>(left->layout())->insertWidget(1, m_filter);
  auto* centre = new QWidget;
  auto* centreLayout = new QVBoxLayout(centre);
  centreLayout->setContentsMargins(0, 0, 0, 0);
  centreLayout->addWidget(m_hint);
  centreLayout->addWidget(m_reviewLine);
  centreLayout->addWidget(m_canvas, 1);
  auto* right = new QSplitter(Qt::Vertical);
  right->addWidget(titled(tr("Triplets"), m_triplets));
  right->addWidget(titled(tr("Validation"), m_violations, m_datasetCount));
  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(left);
  split->addWidget(centre);
  split->addWidget(right);
  split->setStretchFactor(1, 1);
  split->setSizes({270, 690, 440});
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(split);

  connect(m_canvas, &AnnotationCanvas::boxDrawn, this, &AnnotateWorkspace::showClassPicker);
  connect(m_canvas, &AnnotationCanvas::relationRequested, this, &AnnotateWorkspace::showPredicatePicker);
  connect(m_canvas, &AnnotationCanvas::deleteRequested, this, [this](int object) { m_document->removeObject(m_image, object); });
  connect(m_canvas, &AnnotationCanvas::modeChanged, this, [this](AnnotationCanvas::Mode mode) {
    m_hint->setText(mode == AnnotationCanvas::Mode::Box        ? tr("Box mode (W): drag a box, then pick its class. Esc: select mode")
                    : mode == AnnotationCanvas::Mode::Relation ? tr("Relation mode (R): click the subject, then the object. Esc: select mode")
                                                               : tr("Select mode: drag to move, corners to resize, arrows nudge, Delete removes. W: boxes, R: relations"));
  });
  emit m_canvas->modeChanged(AnnotationCanvas::Mode::Select);
  connect(m_classPicker, &ChoicePopup::chosen, this, [this](const QString& cls, bool) {
    m_recentClasses.removeAll(cls);
    m_recentClasses.prepend(cls);
    if (m_classThen) {
      const auto then = std::exchange(m_classThen, {});
      then(cls);
      m_canvas->setFocus();
      return;
    }
    const QRectF r = m_pendingBox;
    m_canvas->setPendingBox({});
    const int object = m_document->addObject(m_image, cls, {r.x(), r.y(), r.width(), r.height()});
    m_canvas->selectObject(object);
    m_canvas->setFocus();
  });
  connect(m_classPicker, &ChoicePopup::cancelled, m_canvas, [this] {
    m_classThen = {};
    m_canvas->setPendingBox({});
    m_canvas->setFocus();
  });
  connect(m_predicatePicker, &ChoicePopup::chosen, this, [this](const QString& predicate, bool allowed) {
    if (!allowed && !confirmRefused(predicate)) {
      m_editedTriplet = -1;
      m_canvas->setFocus();
      return;
    }
    if (m_editedTriplet >= 0) m_document->setTripletPredicate(m_image, m_editedTriplet, predicate);
    else m_document->addTriplet(m_image, m_pendingSubject, predicate, m_pendingObject);
    m_editedTriplet = -1;
    m_canvas->setFocus();
  });
  connect(m_predicatePicker, &ChoicePopup::cancelled, m_canvas, [this] {
    m_editedTriplet = -1;
    m_canvas->setFocus();
  });
  connect(document, &AnnotationDocument::violationsChanged, this, &AnnotateWorkspace::updateCounts);
  connect(document, &AnnotationDocument::autosaveChanged, this, &AnnotateWorkspace::updateCounts);
  connect(document, &AnnotationDocument::reset, this, [this] {
    m_image = -1;
    setImage(m_document->imageCount() ? 0 : -1);
  });
}

void AnnotateWorkspace::setImage(int image) {
  if (image == m_image) return;
  if (m_document->isModified()) m_document->writeAutosave();  // on every image change
  m_image = image;
  m_canvas->setImage(image);
  m_tripletModel->setImage(image);
  m_violationModel->setImage(image);
  m_objectModel->setImage(image);
  const QModelIndex want = m_imageProxy->mapFromSource(m_imageModel->index(image));
  if (want.isValid() && m_imageList->currentIndex() != want) m_imageList->setCurrentIndex(want);
  updateCounts();
  emit imageChanged(image);
}

void AnnotateWorkspace::nextImage() {
  if (m_imageModel->sortsByAnnotateNext()) return stepInList(1);
  if (m_image + 1 < m_document->imageCount()) setImage(m_image + 1);
}
void AnnotateWorkspace::previousImage() {
  if (m_imageModel->sortsByAnnotateNext()) return stepInList(-1);
  if (m_image > 0) setImage(m_image - 1);
}
void AnnotateWorkspace::stepInList(int step) {  // the next image as the list shows them ("annotate next" order)
  const QModelIndex at = m_imageProxy->mapFromSource(m_imageModel->index(m_image));
  const int row = at.isValid() ? at.row() + step : 0;
  if (row >= 0 && row < m_imageProxy->rowCount()) setImage(m_imageProxy->mapToSource(m_imageProxy->index(row, 0)).row());
}

void AnnotateWorkspace::showViolation(int row) {
  const QModelIndex index = m_violationModel->index(row);
  if (!index.isValid()) return;
  m_violations->setCurrentIndex(index);
  std::vector<int> objects;
  for (const QVariant& v : index.data(ViolationListModel::ObjectsRole).toList()) objects.push_back(v.toInt());
  m_canvas->highlight(objects);
}

void AnnotateWorkspace::deleteSelection() {
  if (m_image < 0) return;
  const QModelIndex row = m_triplets->currentIndex();
  if (m_triplets->hasFocus() && row.isValid()) m_document->removeTriplet(m_image, row.row());
  else if (m_canvas->selectedObject() >= 0) m_document->removeObject(m_image, m_canvas->selectedObject());
}

void AnnotateWorkspace::updateCounts() {
  m_progress->setText(tr("%1 of %2 annotated").arg(m_document->annotatedImages()).arg(m_document->imageCount()));
  const int total = m_document->totalViolations();
  QString text = total ? tr("Dataset: %1 in %2").arg(counted(total, tr("violation"), tr("violations")),
                                                    counted(m_document->imagesWithViolations(), tr("image"), tr("images")))
                       : tr("Dataset: no violations");
  const QString autosave = m_document->autosaveError();
  if (!autosave.isEmpty()) text += QLatin1Char('\n') + autosave;  // the one thing crash recovery relies on
  m_datasetCount->setText(text);
  m_datasetCount->setStyleSheet(total || !autosave.isEmpty() ? QStringLiteral("color:#b01e1e;") : QStringLiteral("color:#2c782c;"));
}

void AnnotateWorkspace::pickClass(const QPoint& viewportAt, std::function<void(const QString&)> then) {
  showClassPicker({}, viewportAt);
  m_classThen = std::move(then);
}

void AnnotateWorkspace::showClassPicker(const QRectF& box, const QPoint& at) {
  m_classThen = {};
  m_pendingBox = box;
  m_canvas->setPendingBox(box);  // the box stays drawn while its class is picked
  std::vector<Choice> recent, rest;
  for (const auto& [label, path] : m_document->classOptions())
    (m_recentClasses.contains(label) ? recent : rest).push_back({label, path, true});
  std::sort(recent.begin(), recent.end(), [this](const Choice& a, const Choice& b) { return m_recentClasses.indexOf(a.text) < m_recentClasses.indexOf(b.text); });
  recent.insert(recent.end(), rest.begin(), rest.end());
  m_classPicker->setChoices(recent);
  m_classPicker->showAt(m_canvas->mapTo(this, at));
}

void AnnotateWorkspace::editTriplet(int row) {
  if (m_image < 0 || row < 0 || row >= static_cast<int>(m_document->image(m_image).triplets.size())) return;
  const Triplet& t = m_document->image(m_image).triplets[static_cast<size_t>(row)];
  showPredicatePicker(t.s, t.o, m_canvas->viewportPoint({m_document->image(m_image).objects[static_cast<size_t>(t.o)].box.x,
                                                         m_document->image(m_image).objects[static_cast<size_t>(t.o)].box.y}));
  m_editedTriplet = row;
}

void AnnotateWorkspace::showPredicatePicker(int subject, int object, const QPoint& at) {
  m_editedTriplet = -1;
  m_pendingSubject = subject;
  m_pendingObject = object;
  std::vector<Choice> choices;
  m_offered = m_document->predicateOptions(m_image, subject, object);
  for (const PairPredicate& o : m_offered)
    choices.push_back({QString::fromStdString(o.name), QString::fromStdString(o.reason), o.allowed, QString::fromStdString(o.warning)});
  m_predicatePicker->setChoices(choices);
  m_predicatePicker->showAt(m_canvas->mapTo(this, at));
}

void AnnotateWorkspace::setAgreement(std::vector<double> agreement) { m_imageModel->setAgreement(std::move(agreement)); }

void AnnotateWorkspace::setAnnotateNext(std::vector<int> place) {
  const bool on = !place.empty();
  m_imageModel->setAnnotateNext(std::move(place));
  m_imageProxy->setSortRole(ImageListModel::SortRole);
  m_imageProxy->sort(on ? 0 : -1);
  if (!on) m_imageProxy->invalidate();  // back to the dataset's order
  if (m_image >= 0) m_imageList->scrollTo(m_imageProxy->mapFromSource(m_imageModel->index(m_image)));
}

void AnnotateWorkspace::applyImageFilter(const QString& text) {
  // Filtering shows and hides rows; it never changes the image shown (its row may be hidden meanwhile).
  m_filtering = true;
  m_imageProxy->setFilterFixedString(text.trimmed());
  const QModelIndex shown = m_imageProxy->mapFromSource(m_imageModel->index(m_image));
  if (shown.isValid()) m_imageList->setCurrentIndex(shown);
  else m_imageList->selectionModel()->clear();
  m_filtering = false;
}

void AnnotateWorkspace::setReviewLine(const QString& text) {
  m_reviewLine->setText(text);
  m_reviewLine->setVisible(!text.isEmpty());
}

bool AnnotateWorkspace::confirmRefused(const QString& predicate) {
  if (m_unasked.contains(predicate)) return true;
  QString reason;  // as the picker showed it
  for (const PairPredicate& o : m_offered)
    if (QString::fromStdString(o.name) == predicate) reason = QString::fromStdString(o.reason);
  RefusedAnswer answer = RefusedAnswer::Cancel;
  if (m_confirmRefused) {
    answer = m_confirmRefused(predicate, reason);
  } else {
    QMessageBox box(QMessageBox::Question, tr("The ontology refuses this triplet"),
                    tr("%1\n\nCreate it anyway? It will be flagged in the validation panel (the ontology may be what is wrong).").arg(reason),
                    QMessageBox::NoButton, this);
    QPushButton* create = box.addButton(tr("Create"), QMessageBox::AcceptRole);
    QPushButton* always = box.addButton(tr("Create, and don't ask again for \"%1\"").arg(predicate), QMessageBox::YesRole);
    box.addButton(QMessageBox::Cancel);
    box.setDefaultButton(create);
    box.exec();
    answer = box.clickedButton() == create ? RefusedAnswer::Create : box.clickedButton() == always ? RefusedAnswer::CreateAndStopAsking : RefusedAnswer::Cancel;
  }
  if (answer == RefusedAnswer::CreateAndStopAsking) m_unasked.insert(predicate);
  return answer != RefusedAnswer::Cancel;
}

}  // namespace ogsgg
