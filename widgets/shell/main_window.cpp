#include "widgets/shell/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDialog>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTableView>
#include <QTabWidget>
#include <QUndoView>
#include <QVBoxLayout>

#include "core/scene/formats/label_studio.h"
#include "core/scene/image_files.h"
#include "widgets/annotate/annotate_workspace.h"
#include "widgets/annotate/annotation_canvas.h"
#include "widgets/annotate/annotation_document.h"
#include "widgets/annotate/annotation_models.h"
#include "widgets/assist/assist_actions.h"
#include "widgets/assist/assist_controller.h"
#include "widgets/ontology/ontology_panel.h"
#include "widgets/predict/comparison_view.h"
#include "widgets/predict/dataset_evaluation_view.h"
#include "widgets/predict/import_predictions_dialog.h"
#include "widgets/predict/predict_panel.h"
#include "widgets/predict/prediction_runner.h"
#include "widgets/predict/scene_graph_view.h"
#include "widgets/compare/compare_actions.h"
#include "widgets/compare/compare_panel.h"
#include "widgets/review/review_panel.h"
#include "widgets/review/review_runner.h"
#include "widgets/shell/key_sheet.h"

namespace ogsgg {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), m_document(new AnnotationDocument(this)), m_ontologyPanel(new OntologyPanel),
      m_workspace(new AnnotateWorkspace(m_document)), m_predict(new PredictPanel(m_document)),
      m_assist(new AssistController(m_document, m_predict->runner(), this)), m_tabs(new QTabWidget),
      m_errorBanner(new QLabel) {
  setWindowTitle(tr("OG-SGG Studio"));
  m_project.annotator = QSettings().value(QStringLiteral("annotator")).toString();  // a person's name outlives projects
  m_document->setAnnotator(m_project.annotator);
  m_errorBanner->setObjectName(QStringLiteral("errorBanner"));
  m_errorBanner->setWordWrap(true);
  m_errorBanner->setStyleSheet(QStringLiteral("background:#fde2e1; color:#8a1c12; padding:6px;"));
  m_errorBanner->hide();
  m_tabs->addTab(m_workspace, tr("Annotate"));
  m_tabs->addTab(m_ontologyPanel, tr("Ontology"));
  auto* central = new QWidget;
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(m_errorBanner);
  layout->addWidget(m_tabs, 1);
  setCentralWidget(central);

  auto* history = new QDockWidget(tr("Undo history"), this);
  history->setObjectName(QStringLiteral("undoDock"));
  history->setWidget(new QUndoView(m_document->undoStack()));
  addDockWidget(Qt::RightDockWidgetArea, history);
  history->hide();
  auto* objects = new QDockWidget(tr("Objects"), this);
  objects->setObjectName(QStringLiteral("objectDock"));
  objects->setWidget(m_workspace->objectList());
  addDockWidget(Qt::RightDockWidgetArea, objects);
  auto* graphs = new QDockWidget(tr("Scene graph: baseline and OG-SGG"), this);
  graphs->setObjectName(QStringLiteral("predictDock"));
  graphs->setWidget(m_predict);
  addDockWidget(Qt::BottomDockWidgetArea, graphs);
  resizeDocks({graphs}, {470}, Qt::Vertical);
  resizeDocks({objects}, {150}, Qt::Horizontal);  // a narrow list beside the triplets; the canvas keeps the room
  m_review = new ReviewPanel(m_document, m_predict->runner());
  auto* review = new QDockWidget(tr("Review"), this);
  review->setObjectName(QStringLiteral("reviewDock"));
  review->setWidget(m_review);
  addDockWidget(Qt::BottomDockWidgetArea, review);
  tabifyDockWidget(graphs, review);
  m_compare = new ComparePanel(m_document);
  auto* compare = new QDockWidget(tr("Compare"), this);
  compare->setObjectName(QStringLiteral("compareDock"));
  compare->setWidget(m_compare);
  addDockWidget(Qt::BottomDockWidgetArea, compare);
  tabifyDockWidget(graphs, compare);
  graphs->raise();
  connect(m_review, &ReviewPanel::showFinding, this, [this](int image, const std::vector<int>& highlighted) {
    if (image != m_workspace->currentImage()) m_workspace->setImage(image);
    m_workspace->canvas()->highlight(highlighted);
  });
  connect(m_workspace, &AnnotateWorkspace::imageChanged, m_review, &ReviewPanel::setImageFilter);
  connect(m_review, &ReviewPanel::annotateNextReady, this, [this] {
    if (m_sortAnnotateNext && m_sortAnnotateNext->isChecked()) applyAnnotateNext();
  });
  connect(m_workspace, &AnnotateWorkspace::imageChanged, m_predict, &PredictPanel::setImage);
  connect(m_workspace, &AnnotateWorkspace::imageChanged, m_assist, &AssistController::setImage);
  connect(m_predict->view(), &ComparisonView::hoveredPair, this, [this](int s, int o) {
    m_workspace->canvas()->highlight(s >= 0 ? std::vector<int>{s, o} : std::vector<int>{});
  });
  connect(m_predict, &PredictPanel::failed, this, &MainWindow::showError);
  connect(m_predict->runner(), &PredictionRunner::modelLoaded, this,
          [this](const QString& name) { statusBar()->showMessage(tr("Model %1 loaded: F5 runs it on this image").arg(name), 8000); });
  buildMenus();
  connect(m_document->undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
  // The ontology view's semantics is the studio's: validation, the predict view and dataset evaluation follow it.
  connect(m_ontologyPanel, &OntologyPanel::semanticsChosen, m_document, &AnnotationDocument::setSemantics);
  connect(m_document, &AnnotationDocument::semanticsChanged, this, [this] {
    m_ontologyPanel->setSemantics(m_document->semantics());
    statusBar()->showMessage(m_document->semantics() == Semantics::Paper ? tr("Semantics: the paper's axioms only")
                                                                         : tr("Semantics: with class restrictions and property chains"));
  });
  connect(m_workspace, &AnnotateWorkspace::imageChanged, this, [this](int i) {
    if (i >= 0) statusBar()->showMessage(tr("Image %1 of %2: %3").arg(i + 1).arg(m_document->imageCount()).arg(QString::fromStdString(m_document->image(i).id)));
  });
  connect(m_document, &AnnotationDocument::autosaveChanged, this, [this] {
    const QString error = m_document->autosaveError();
    if (!error.isEmpty()) statusBar()->showMessage(error);
    else statusBar()->showMessage(tr("Autosave works again"), 5000);
  });
  statusBar()->showMessage(tr("Open a project (Ctrl+O) or an image folder; F1 lists the keys"));
  resize(1500, 1000);
}

MainWindow::~MainWindow() {
  // Tiled's order: first what works on the document (model assistance and its worker threads), then every
  // view of it (the docks, the tabs and the panels in them, whose destructors stop their own workers), and
  // the document last, explicitly, so no view ever outlives it, nor hears it go.
  delete m_assist;
  m_assist = nullptr;
  delete m_shortcuts;
  for (QDockWidget* dock : findChildren<QDockWidget*>(Qt::FindDirectChildrenOnly)) delete dock;
  delete takeCentralWidget();
  delete m_document;
  m_document = nullptr;
}

void MainWindow::buildMenus() {
  auto add = [this](QMenu* menu, const QString& text, const QKeySequence& key, const QString& tip, auto slot) {
    QAction* a = menu->addAction(text);
    a->setShortcut(key);
    a->setToolTip(tip);
    a->setStatusTip(tip);
    connect(a, &QAction::triggered, this, slot);
    return a;
  };
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->setToolTipsVisible(true);
  add(file, tr("&Open Project..."), QKeySequence::Open, tr("Open a .ogsgg-project file (ontology, dataset and image folder)"), [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Open Project"), {}, tr("OG-SGG projects (*.ogsgg-project)"));
    if (!p.isEmpty()) openProjectFile(p);
  });
  add(file, tr("Open &Dataset..."), QKeySequence(),
      tr("Open a dataset with the current ontology: og-sgg JSON, SGG-Benchmark COCO, OpenPSG, Label Studio, TERESA, VG-SGG"), [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Open Dataset"), {}, tr("Datasets (*.json *.json.xz *.txt *.h5);;All files (*)"));
    if (!p.isEmpty()) openProject({m_project.ontology, p, {}});
  });
  add(file, tr("Open &Image Folder..."), QKeySequence(), tr("Start a new dataset from every image in a folder"), [this] {
    const QString d = QFileDialog::getExistingDirectory(this, tr("Open Image Folder"));
    if (!d.isEmpty()) openImageFolder(d);
  });
  add(file, tr("Open O&ntology..."), QKeySequence(), tr("Validate against another OWL ontology (RDF/XML, Turtle, N-Triples)"), [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Open Ontology"), {}, tr("OWL ontologies (*.owl *.rdf *.ttl *.nt);;All files (*)"));
    if (!p.isEmpty()) openOntology(p);
  });
  m_recentMenu = file->addMenu(tr("&Recent Projects"));
  refreshRecentMenu();
  file->addSeparator();
  add(file, tr("&Save"), QKeySequence::Save, tr("Write the dataset atomically, in the format it came in (og-sgg JSON, SGG-Benchmark COCO); others need Save As"), [this] { save(); });
  add(file, tr("Annotator &Name..."), QKeySequence(), tr("Who annotates: each image you edit records your name and the time"), [this] {
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("Annotator Name"), tr("Your name, written into each image you edit (and into the project file):"),
                                               QLineEdit::Normal, m_project.annotator, &ok)
                             .trimmed();
    if (ok) setAnnotator(name);
  });
  add(file, tr("Save Project &As..."), QKeySequence(), tr("Write a project file that remembers ontology, dataset, images and annotator"), [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Save Project"), {}, tr("OG-SGG projects (*.ogsgg-project)"));
    QString error;
    if (!p.isEmpty() && !m_project.write(p, &error)) showError(error);
  });
  add(file, tr("&Export Dataset As..."), QKeySequence(),
      tr("Write the annotations for another tool: SGG-Benchmark COCO with relations, OpenPSG psg.json, Label Studio (with its labelling "
         "config), og-sgg JSON"),
      [this] {
        // The writable JSON formats, their file-dialog filters in the registry's words; the chosen filter is the format.
        QStringList filters;
        std::vector<std::string> names;
        for (const DatasetFormat* f : datasetFormats())
          if (f->canWrite() && f->name() != "teresa") {
            filters << QString::fromStdString(f->description() + " (" + f->fileFilter() + ")");
            names.push_back(f->name());
          }
        QString chosen;
        const QString p = QFileDialog::getSaveFileName(this, tr("Export Dataset As"), {}, filters.join(QStringLiteral(";;")), &chosen);
        if (p.isEmpty()) return;
        const qsizetype at = filters.indexOf(chosen);
        QString error;
        if (!m_document->exportDataset(p, names[static_cast<size_t>(at < 0 ? 0 : at)], &error)) showError(error);
        else statusBar()->showMessage(tr("Wrote %1").arg(p));
      });
  add(file, tr("Export &TERESA..."), QKeySequence(), tr("Write the annotations as a TERESA folder (labels.txt, YOLO boxes, relations.txt)"), [this] {
    const QString d = QFileDialog::getExistingDirectory(this, tr("Export TERESA into"));
    QString error;
    if (!d.isEmpty() && !m_document->exportTeresa(d, &error)) showError(error);
  });
  file->addSeparator();
  add(file, tr("Open &Model Weights..."), QKeySequence(), tr("Use another scene graph model (.safetensors written by ogsgg train)"), [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Open Model Weights"), {}, tr("Weights (*.safetensors)"));
    if (p.isEmpty()) return;
    m_predict->runner()->loadModel(p);  // in a worker: modelLoaded or failed follows
    statusBar()->showMessage(tr("Loading %1…").arg(QFileInfo(p).fileName()));
  });
  add(file, tr("&Import Scores..."), QKeySequence(), tr("Use a score file (zip of <image id>.npy, or JSON) instead of a model"), [this] {
    const QString p = QFileDialog::getOpenFileName(this, tr("Import Scores"), {}, tr("Scores (*.zip *.json)"));
    QString error;
    if (!p.isEmpty() && !m_predict->runner()->importScores(p, &error)) showError(error);
  });
  add(file, tr("Import &Predictions..."), QKeySequence(),
      tr("Show a model's own output on its boxes: Scene-Graph-Benchmark's custom_prediction.json (custom_data_info.json beside it)"), [this] {
        ImportPredictionsDialog dialog(m_document->dataset().predicates, this);
        if (dialog.exec() != QDialog::Accepted) return;
        QString error;
        QStringList notes;
        if (!m_predict->runner()->importPredictions(dialog.source(), &error, &notes)) return showError(error);
        statusBar()->showMessage(notes.isEmpty() ? tr("Predictions imported: F5 shows them on their boxes") : notes.join(QStringLiteral("; ")));
      });
  QMenu* exports = file->addMenu(tr("E&xport Scene Graph"));
  exports->setToolTipsVisible(true);
  for (bool ogsgg : {false, true})
    add(exports, ogsgg ? tr("OG-SGG Graph (SVG, PNG or DOT)...") : tr("Baseline Graph (SVG, PNG or DOT)..."), QKeySequence(),
        tr("The graph as drawn, by the file's extension"), [this, ogsgg] {
          const QString p = QFileDialog::getSaveFileName(this, tr("Export Graph"), {}, tr("SVG (*.svg);;PNG (*.png);;Graphviz DOT (*.dot)"));
          QString error;
          if (!p.isEmpty() && !(ogsgg ? m_predict->view()->ogsggView() : m_predict->view()->baselineView())->save(p, &error)) showError(error);
        });
  add(exports, tr("Scene Graph as &Turtle..."), QKeySequence(), tr("The OG-SGG graph as RDF individuals of the ontology"), [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Export Turtle"), {}, tr("Turtle (*.ttl)"));
    QString error;
    if (!p.isEmpty() && !m_predict->exportTurtle(p, &error)) showError(error);
  });
  add(exports, tr("&Scores..."), QKeySequence(), tr("The predicted images' scores as a score zip (ogsgg evaluate --scores)"), [this] {
    const QString p = QFileDialog::getSaveFileName(this, tr("Export Scores"), {}, tr("Score zip (*.zip)"));
    QString error;
    if (!p.isEmpty() && !m_predict->runner()->exportScores(p, &error)) showError(error);
  });

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->setToolTipsVisible(true);
  QAction* undo = m_document->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  undo->setToolTip(tr("Undo the last edit"));
  QAction* redo = m_document->undoStack()->createRedoAction(this, tr("&Redo"));
  // Ctrl+Shift+Z and the platform's redo keys, each once: a key listed twice is an "ambiguous shortcut" and does nothing.
  QList<QKeySequence> redoKeys{QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)};
  for (const QKeySequence& k : QKeySequence::keyBindings(QKeySequence::Redo))
    if (!redoKeys.contains(k)) redoKeys << k;
  redo->setShortcuts(redoKeys);
  redo->setToolTip(tr("Redo the edit undone last"));
  edit->addAction(undo);
  edit->addAction(redo);
  add(edit, tr("&Delete"), QKeySequence::Delete, tr("Delete the selected box (and its triplets) or the selected triplet"),
      [this] { m_workspace->deleteSelection(); });

  QMenu* tools = menuBar()->addMenu(tr("&Tools"));
  tools->setToolTipsVisible(true);
  auto* modes = new QActionGroup(this);
  auto mode = [&](const QString& text, const QKeySequence& key, AnnotationCanvas::Mode m, const QString& tip) {
    QAction* a = add(tools, text, key, tip, [this, m] { m_workspace->canvas()->setMode(m); });
    a->setCheckable(true);
    modes->addAction(a);
    connect(m_workspace->canvas(), &AnnotationCanvas::modeChanged, a, [a, m](AnnotationCanvas::Mode now) { a->setChecked(now == m); });
    return a;
  };
  mode(tr("&Select"), QKeySequence(Qt::Key_Escape), AnnotationCanvas::Mode::Select, tr("Select, move and resize boxes"))->setChecked(true);
  mode(tr("Draw &Boxes"), QKeySequence(Qt::Key_W), AnnotationCanvas::Mode::Box, tr("Drag a box, then pick its class"));
  mode(tr("Draw &Relations"), QKeySequence(Qt::Key_R), AnnotationCanvas::Mode::Relation, tr("Click the subject, then the object, then pick a predicate"));
  tools->addSeparator();
  QAction* implied = add(tools, tr("Show &Implied Triplets"), QKeySequence(Qt::Key_I), tr("Draw the triplets the ontology implies, dashed"),
                         [this](bool on) { m_workspace->canvas()->setShowImplied(on); });
  implied->setCheckable(true);
  add(tools, tr("&Predict"), QKeySequence(Qt::Key_F5), tr("Run the model on this image's boxes; baseline and OG-SGG graphs below"),
      [this] { m_predict->predict(); });
  add(tools, tr("&Evaluate Dataset"), QKeySequence(), tr("Predict every annotated image and report R@K / mR@K as ogsgg evaluate"),
      [this] { m_predict->datasetEvaluation()->evaluate(); });
  add(tools, tr("&Fit Image"), QKeySequence(Qt::Key_F), tr("Fit the image in the canvas"), [this] { m_workspace->canvas()->fit(); });
  add(tools, tr("Re&view Dataset"), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R),
      tr("Likely annotation errors of every image, best first (the Review panel: A applies a fix, X dismisses it)"), [this] {
        auto* dock = findChild<QDockWidget*>(QStringLiteral("reviewDock"));
        dock->show();
        dock->raise();
        m_review->refresh();
        m_review->table()->setFocus();
      });
  file->addSeparator();
  addCompareActions(file, compareContext());
  file->addSeparator();
  addAssistActions(file, tools,
                   {m_assist, m_workspace, m_workspace->canvas(), m_document, this, [this](const QString& m) { showError(m); },
                    [this](const QString& m) { statusBar()->showMessage(m, 8000); }});
  file->addSeparator();
  add(file, tr("&Quit"), QKeySequence::Quit, tr("Quit (asks about unsaved changes)"), [this] { close(); });

  QMenu* go = menuBar()->addMenu(tr("&Go"));
  go->setToolTipsVisible(true);
  add(go, tr("&Next Image"), QKeySequence(Qt::Key_PageDown), tr("The next image of the list"), [this] { m_workspace->nextImage(); });
  add(go, tr("&Previous Image"), QKeySequence(Qt::Key_PageUp), tr("The previous image of the list"), [this] { m_workspace->previousImage(); });

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(findChild<QDockWidget*>(QStringLiteral("undoDock"))->toggleViewAction());
  view->addAction(findChild<QDockWidget*>(QStringLiteral("predictDock"))->toggleViewAction());
  view->addAction(findChild<QDockWidget*>(QStringLiteral("objectDock"))->toggleViewAction());
  view->addAction(findChild<QDockWidget*>(QStringLiteral("reviewDock"))->toggleViewAction());
  addCompareViewActions(view, compareContext());
  view->addSeparator();
  m_sortAnnotateNext = add(view, tr("Sort Images by &Annotate Next"), QKeySequence(),
                           tr("The images without triplets first, those the model and the ontology say are most worth annotating next"),
                           [this](bool on) {
                             if (!on) return m_workspace->setAnnotateNext({});
                             if (m_review->runner()->report()) applyAnnotateNext();
                             m_review->refresh();  // the ranking comes with the review, off the UI thread
                           });
  m_sortAnnotateNext->setCheckable(true);
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  add(help, tr("&Keyboard Shortcuts"), QKeySequence(Qt::Key_F1), tr("Every key of the studio"), [this] { showShortcuts(); });
}

CompareActionsContext MainWindow::compareContext() {
  return {m_compare, m_workspace, findChild<QDockWidget*>(QStringLiteral("compareDock")), this, [this](const QString& m) { showError(m); },
          [this](const QString& m) { statusBar()->showMessage(m, 8000); }};
}

bool MainWindow::compareWith(const QString& path, const QString& annotator) { return openComparison(compareContext(), path, annotator); }

void MainWindow::applyAnnotateNext() {
  std::vector<int> place(static_cast<size_t>(m_document->imageCount()), -1);
  const auto& next = m_review->runner()->annotateNext();
  for (size_t r = 0; r < next.size(); ++r)
    if (next[r].image < place.size()) place[next[r].image] = static_cast<int>(r);
  m_workspace->setAnnotateNext(std::move(place));
  statusBar()->showMessage(tr("Images sorted by annotate next: %1 without triplets ranked").arg(next.size()), 8000);
}

void MainWindow::showShortcuts() {
  // A window of ours (Esc closes it; it goes with the main window, so quitting with it open ends the studio).
  if (!m_shortcuts) m_shortcuts = new KeySheet(this);
  m_shortcuts->show();
  m_shortcuts->raise();
  m_shortcuts->activateWindow();
}

void MainWindow::clearError() {
  m_lastError.clear();
  m_errorBanner->clear();
  m_errorBanner->hide();
}

void MainWindow::showError(const QString& message) {
  m_lastError = message;
  m_errorBanner->setText(message);
  m_errorBanner->show();
}

bool MainWindow::openOntology(const QString& path) {
  auto loaded = Ontology::load(path.toStdString());
  if (!loaded) {
    showError(tr("Could not open the ontology: %1").arg(QString::fromStdString(loaded.error().what())));
    return false;
  }
  clearError();
  m_ontology = std::make_shared<const Ontology>(std::move(loaded).value());
  m_ontologyPanel->setOntology(m_ontology);
  m_document->setOntology(m_ontology);
  m_project.ontology = path;
  updateTitle();
  statusBar()->showMessage(tr("%1: %2 classes, %3 predicates, %4 notes")
                               .arg(path)
                               .arg(m_ontology->declaredClasses().size())
                               .arg(m_ontology->propertyCount())
                               .arg(m_ontology->report().size()));
  return true;
}

bool MainWindow::confirmDiscard() {
  if (!m_document->isModified()) return true;
  const int answer = m_closeAnswer ? m_closeAnswer()
                                   : QMessageBox::question(this, tr("Unsaved changes"), tr("Save the changes to %1?").arg(m_document->datasetPath()),
                                                           QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
  if (answer == QMessageBox::Save) return save();
  if (answer == QMessageBox::Discard) {
    m_document->discardAutosave();
    return true;
  }
  return false;
}

bool MainWindow::openProject(const Project& project) {
  if (!confirmDiscard()) return false;
  if (!project.ontology.isEmpty() && project.ontology != m_project.ontology && !openOntology(project.ontology)) return false;
  const QString images = project.images.isEmpty() ? QString::fromStdString(imagesDirBeside(project.dataset.toStdString())) : project.images;
  bool recover = false;
  if (AnnotationDocument::hasNewerAutosave(project.dataset)) {
    recover = m_recoveryAnswer ? m_recoveryAnswer(project.dataset)
                               : QMessageBox::question(this, tr("Recover unsaved annotations?"),
                                                       tr("An autosave of %1 is newer than the file: the studio was closed without saving. "
                                                          "Recover those annotations?")
                                                           .arg(project.dataset)) == QMessageBox::Yes;
    if (!recover) m_document->discardAutosave();
  }
  // A Label Studio export with several annotators: whose annotations to open (never merged, never guessed).
  QString annotator;
  if (const DatasetFormat* format = datasetFormatFor(project.dataset.toStdString()); format && format->name() == "label-studio" && !recover) {
    auto all = readLabelStudioAnnotators(project.dataset.toStdString());
    if (all && all->size() > 1) {
      QStringList names;
      for (const AnnotatorDataset& a : *all) names << QString::fromStdString(a.annotator);
      annotator = m_annotatorAnswer ? m_annotatorAnswer(names)
                                    : QInputDialog::getItem(this, tr("Whose annotations?"),
                                                            tr("%1 holds the annotations of %2 annotators. Open whose?").arg(project.dataset).arg(names.size()),
                                                            names, 0, false);
      if (annotator.isEmpty()) return false;
    }
  }
  QString error;
  if (!m_document->open(project.dataset, images, &error, recover, annotator)) {
    showError(tr("Could not open the dataset: %1").arg(error));
    return false;
  }
  if (!recover) m_document->discardAutosave();
  clearError();
  if (const int missing = m_document->missingImageFiles())
    showError(tr("%1 of %2 images have no file in %3 (looked for <id>.png, .jpg, .jpeg, .bmp, .tif): their boxes are drawn on grey. "
                 "Give the images folder with --images or in the project file.")
                  .arg(missing)
                  .arg(m_document->imageCount())
                  .arg(images));
  m_project = {m_project.ontology, project.dataset, images, project.annotator.isEmpty() ? m_project.annotator : project.annotator};
  m_document->setAnnotator(m_project.annotator);
  rememberProject(m_project);
  m_tabs->setCurrentWidget(m_workspace);
  updateTitle();
  return true;
}

void MainWindow::setAnnotator(const QString& name) {
  QString clean = name.left(200);
  clean.erase(std::remove_if(clean.begin(), clean.end(), [](QChar c) { return c.unicode() < 0x20 || c.unicode() == 0x7f; }), clean.end());
  m_project.annotator = clean;
  m_document->setAnnotator(clean);
  QSettings().setValue(QStringLiteral("annotator"), clean);
  statusBar()->showMessage(clean.isEmpty() ? tr("No annotator name: edits record nobody") : tr("Edits now record %1 as their annotator").arg(clean), 8000);
}

bool MainWindow::openProjectFile(const QString& path) {
  QString error;
  auto p = Project::read(path, &error);
  if (!p) {
    showError(error);
    return false;
  }
  return openProject(*p);
}

bool MainWindow::openImageFolder(const QString& dir) {
  if (!confirmDiscard()) return false;
  QString error;
  QStringList skipped;
  if (!m_document->openImageFolder(dir, &error, &skipped)) {
    showError(error);
    return false;
  }
  clearError();
  if (!skipped.isEmpty())
    showError(tr("%1 left out of %2: %3").arg(counted(skipped.size(), tr("file"), tr("files")), dir, skipped.join(QStringLiteral("; "))));
  m_project = {m_project.ontology, m_document->datasetPath(), dir, m_project.annotator};
  updateTitle();
  return true;
}

bool MainWindow::save() {
  QString error;
  if (!m_document->save(&error)) {
    showError(tr("Could not save: %1").arg(error));
    return false;
  }
  m_project.dataset = m_document->datasetPath();
  rememberProject(m_project);
  statusBar()->showMessage(tr("Saved %1").arg(m_document->datasetPath()), 5000);
  return true;
}

namespace {

// One entry per (ontology, dataset), whatever path spelled them: absolute and canonical where the file exists.
QString canonical(const QString& path) {
  if (path.isEmpty()) return path;
  const QFileInfo info(path);
  const QString c = info.canonicalFilePath();
  return c.isEmpty() ? info.absoluteFilePath() : c;
}

}  // namespace

void MainWindow::rememberProject(const Project& p) {
  QSettings settings;
  QStringList recent = settings.value(QStringLiteral("recentProjects")).toStringList();
  const Project c{canonical(p.ontology), canonical(p.dataset), canonical(p.images)};
  const QString entry = c.ontology + QLatin1Char('\n') + c.dataset + QLatin1Char('\n') + c.images;
  recent.erase(std::remove_if(recent.begin(), recent.end(),
                              [&](const QString& e) {
                                const QStringList parts = e.split(QLatin1Char('\n'));
                                return parts.size() != 3 || (canonical(parts[0]) == c.ontology && canonical(parts[1]) == c.dataset);
                              }),
               recent.end());
  recent.prepend(entry);
  while (recent.size() > 8) recent.removeLast();
  settings.setValue(QStringLiteral("recentProjects"), recent);
  refreshRecentMenu();
}

void MainWindow::refreshRecentMenu() {
  if (!m_recentMenu) return;
  m_recentMenu->clear();
  m_recentMenu->setToolTipsVisible(true);
  for (const QString& entry : QSettings().value(QStringLiteral("recentProjects")).toStringList()) {
    const QStringList parts = entry.split(QLatin1Char('\n'));
    if (parts.size() != 3) continue;
    // "teresa-like.json — /home/me/robot/teresa-like (teresa.owl)": the folder tells two datasets of one name apart.
    const QFileInfo dataset(parts[1]);
    QAction* a = m_recentMenu->addAction(tr("%1 — %2 (%3)").arg(dataset.fileName(), dataset.absolutePath(), QFileInfo(parts[0]).fileName()));
    a->setToolTip(tr("Dataset: %1\nOntology: %2\nImages: %3").arg(parts[1], parts[0], parts[2]));
    a->setStatusTip(parts[1]);
    connect(a, &QAction::triggered, this, [this, parts] { openProject({parts[0], parts[1], parts[2]}); });
  }
  m_recentMenu->setEnabled(!m_recentMenu->isEmpty());
}

void MainWindow::updateTitle() {
  const QString dataset = m_project.dataset.isEmpty() ? tr("no dataset") : QFileInfo(m_project.dataset).fileName();
  const QString onto = m_project.ontology.isEmpty() ? tr("no ontology") : QFileInfo(m_project.ontology).fileName();
  setWindowTitle(tr("%1%2 — %3 — OG-SGG Studio").arg(dataset, m_document->isModified() ? QStringLiteral(" *") : QString(), onto));
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!confirmDiscard()) {
    event->ignore();
    return;
  }
  if (m_shortcuts) m_shortcuts->close();  // the key list goes with the window
  event->accept();
}

}  // namespace ogsgg
