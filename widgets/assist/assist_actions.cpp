#include "widgets/assist/assist_actions.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenu>

#include "widgets/annotate/annotate_workspace.h"
#include "widgets/annotate/annotation_canvas.h"
#include "widgets/annotate/annotation_document.h"
#include "widgets/assist/assist_controller.h"

namespace ogsgg {

void addAssistActions(QMenu* file, QMenu* tools, const AssistActionsContext& c) {
  if (file == tools) tools->addSeparator();
  AssistController* assist = c.assist;
  AnnotationCanvas* canvas = c.canvas;
  auto add = [&](QMenu* menu, const QString& text, const QList<QKeySequence>& keys, const QString& tip, auto slot) {
    QAction* a = menu->addAction(text);
    a->setShortcuts(keys);
    a->setToolTip(tip);
    a->setStatusTip(tip);
    QObject::connect(a, &QAction::triggered, c.window, slot);
    return a;
  };
  add(file, QObject::tr("Open &Detector..."), {}, QObject::tr("A YOLO detector for proposals: Darknet .cfg + .weights or ONNX, its class names, optionally a class map"),
      [c] {
        const QString model = QFileDialog::getOpenFileName(c.window, QObject::tr("Detector network"), {}, QObject::tr("Detectors (*.cfg *.onnx)"));
        if (model.isEmpty()) return;
        QString weights;
        if (model.endsWith(QStringLiteral(".cfg"), Qt::CaseInsensitive)) {
          weights = QFileDialog::getOpenFileName(c.window, QObject::tr("Darknet weights"), QFileInfo(model).path(), QObject::tr("Weights (*.weights)"));
          if (weights.isEmpty()) return;
        }
        const QString names = QFileDialog::getOpenFileName(c.window, QObject::tr("Detector class names"), QFileInfo(model).path(), QObject::tr("Names (*.names *.txt)"));
        if (names.isEmpty()) return;
        const QString map = QFileDialog::getOpenFileName(c.window, QObject::tr("Class map (cancel: use the detector's names)"), QFileInfo(model).path(),
                                                         QObject::tr("TOML (*.toml)"));
        QString mapName = QStringLiteral("teresa");
        if (!map.isEmpty()) mapName = QInputDialog::getText(c.window, QObject::tr("Class map"), QObject::tr("Table [<name>.class_map]:"), QLineEdit::Normal, mapName);
        c.assist->loadDetector(model, weights, names, map, mapName);  // in a worker: detectorLoaded or failed follows
        c.showStatus(QObject::tr("Loading the detector %1…").arg(QFileInfo(model).fileName()));
      });
  add(file, QObject::tr("Import &Proposals..."), {}, QObject::tr("Boxes to review from a pre-annotated dataset (what ogsgg detect writes), by image id"), [c] {
    const QString p = QFileDialog::getOpenFileName(c.window, QObject::tr("Import Proposals"), {}, QObject::tr("Datasets (*.json *.json.xz)"));
    if (p.isEmpty()) return;
    QString error;
    const int n = c.assist->importProposals(p, &error);
    if (n <= 0) c.showError(error);
    else c.showStatus(QObject::tr("Proposals for %1 images: review with Tab, Enter, C, X").arg(n));
  });
  add(file, QObject::tr("Open Su&ggestion Model..."), {}, QObject::tr("The network whose triplets S suggests (.safetensors written by ogsgg train)"), [c] {
    const QString p = QFileDialog::getOpenFileName(c.window, QObject::tr("Suggestion model"), {}, QObject::tr("Weights (*.safetensors)"));
    if (p.isEmpty()) return;
    c.assist->setSuggestionModel(p, {});  // the vectors it had
    c.showStatus(QObject::tr("S suggests with %1").arg(QFileInfo(p).completeBaseName()));
  });
  if (file != tools) tools->addSeparator();
  add(tools, QObject::tr("&Detect Objects"), {QKeySequence(Qt::Key_D)}, QObject::tr("Propose boxes for this image with the detector (dashed until accepted)"),
      [assist] { assist->detect(); });
  add(tools, QObject::tr("Detect Objects in &All Images"), {QKeySequence(Qt::SHIFT | Qt::Key_D)}, QObject::tr("Propose boxes for every image (cancellable)"),
      [assist] { assist->detectAll(); });
  add(tools, QObject::tr("Cancel Detection"), {}, QObject::tr("Stop detecting after the image in hand"), [assist] { assist->cancelDetection(); });
  add(tools, QObject::tr("&Suggest Triplets"), {QKeySequence(Qt::Key_S)},
      QObject::tr("The network's triplets for these boxes that the ontology allows given the annotation (ghost arrows; refreshed after each edit)"),
      [assist] { assist->suggest(); });
  // Review keys: on the canvas only, and only with something to review.
  QList<QAction*> review;
  review << add(tools, QObject::tr("Accept"), {QKeySequence(Qt::Key_Return), QKeySequence(Qt::Key_Enter), QKeySequence(Qt::Key_A)},
                QObject::tr("Accept the proposal or suggestion under review"), [assist] { assist->acceptCurrent(); });
  // C: the class picker for the proposal under review (accepted as that class) or else for the selected box.
  QAction* changeClass = add(tools, QObject::tr("Accept As / Change Class..."), {QKeySequence(Qt::Key_C)},
                             QObject::tr("Accept the proposal under review as another class, or give the selected box another class (the class picker)"),
                             [assist, canvas, workspace = c.workspace, document = c.document] {
                               const auto item = assist->current();
                               if (item && item->kind == AssistController::Item::Kind::Proposal) {
                                 const Proposal p = assist->review().proposals.at(static_cast<size_t>(item->index));  // (a copy: review() is a temporary)
                                 workspace->pickClass(canvas->viewportPoint({p.box.x, p.box.y + p.box.h}),
                                                      [assist](const QString& cls) { assist->acceptCurrentAs(cls); });
                                 return;
                               }
                               const int image = canvas->image(), object = canvas->selectedObject();
                               if (image < 0 || object < 0 || object >= static_cast<int>(document->image(image).objects.size())) return;
                               const Box& b = document->image(image).objects[static_cast<size_t>(object)].box;
                               workspace->pickClass(canvas->viewportPoint({b.x, b.y + b.h}),
                                                    [document, image, object](const QString& cls) { document->setObjectClass(image, object, cls); });
                             });
  changeClass->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  canvas->addAction(changeClass);
  review << add(tools, QObject::tr("Accept Reversed"), {QKeySequence(Qt::Key_V)},
                QObject::tr("Accept the suggestion stated the other way round (symmetric: swapped; inverse: the inverse predicate)"),
                [assist, c] {
                  if (!assist->acceptCurrentReversed()) c.showStatus(QObject::tr("The ontology gives this predicate no other direction"));
                });
  review << add(tools, QObject::tr("Reject"), {QKeySequence(Qt::Key_X)}, QObject::tr("Reject the proposal or suggestion under review"),
                [assist] { assist->rejectCurrent(); });
  review << add(tools, QObject::tr("Next Proposal or Suggestion"), {QKeySequence(Qt::Key_Tab)}, QObject::tr("Review the next one"), [assist] { assist->next(); });
  review << add(tools, QObject::tr("Accept Proposals ≥ 0.5"), {QKeySequence(Qt::SHIFT | Qt::Key_A)}, QObject::tr("Accept every proposal of confidence 0.5 or more"),
                [assist] { assist->acceptProposalsAbove(0.5f); });
  review << add(tools, QObject::tr("Accept Top 5 Suggestions"), {QKeySequence(Qt::SHIFT | Qt::Key_S)}, QObject::tr("Accept the five best suggestions"),
                [assist] { assist->acceptTopSuggestions(5); });
  for (QAction* a : review) {
    a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    canvas->addAction(a);
  }
  auto refresh = [assist, canvas, review, workspace = c.workspace] {
    const CanvasReview r = assist->review();
    canvas->setReview(r);
    workspace->setReviewLine(assist->describeCurrent());
    const bool any = !r.proposals.empty() || !r.suggestions.empty();
    for (QAction* a : review) a->setEnabled(any);
  };
  // Only the shown image's review is drawn: a detection of all images edits the others without a redraw.
  auto refreshIfShown = [refresh, canvas](int image) {
    if (image == canvas->image()) refresh();
  };
  QObject::connect(assist, &AssistController::suggestionsChanged, canvas, refreshIfShown);
  QObject::connect(assist, &AssistController::currentChanged, canvas, refresh);
  QObject::connect(assist, &AssistController::detected, canvas, refreshIfShown);
  QObject::connect(c.document, &AnnotationDocument::imageEdited, canvas, refreshIfShown);
  QObject::connect(assist, &AssistController::failed, c.window, [c](const QString& m) { c.showError(m); });
  QObject::connect(assist, &AssistController::detectorLoaded, c.window, [c](const QString& name) {
    c.showStatus(QObject::tr("Detector %1 ready: D proposes boxes for this image, Shift+D for all").arg(name));
  });
  QObject::connect(assist, &AssistController::detectionProgress, c.window,
                   [c](int done, int total) { c.showStatus(QObject::tr("Detecting: %1 of %2 images").arg(done).arg(total)); });
  QObject::connect(assist, &AssistController::detectionFinished, c.window,
                   [c](bool cancelled) { c.showStatus(cancelled ? QObject::tr("Detection cancelled") : QObject::tr("Detection done: review with Tab, Enter, X")); });
  refresh();
}

}  // namespace ogsgg
