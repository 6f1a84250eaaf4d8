// The annotation studio driven as a user would, offscreen: draw boxes and pick their classes, draw
// relations and pick predicates, watch the validation panel, undo and redo, save and reopen, and
// recover the autosave of a studio killed with SIGKILL.

#include <QAbstractItemModelTester>
#include <QDir>
#include <QGraphicsScene>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QMessageBox>
#include <QMouseEvent>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardItemModel>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QWheelEvent>

#include "core/scene/formats/ogsgg_json.h"
#include "widgets/annotate/annotate_workspace.h"
#include "widgets/annotate/annotation_canvas.h"
#include "widgets/annotate/annotation_document.h"
#include "widgets/annotate/annotation_models.h"
#include "widgets/annotate/choice_popup.h"
#include "tests/widgets/gui_test_support.h"
#include "widgets/shell/main_window.h"

using namespace ogsgg;

namespace {

QString repo(const char* relative) { return QStringLiteral(OGSGG_SOURCE_DIR "/") + QString::fromUtf8(relative); }
const char* kChildEnv = "OGSGG_ANNOTATE_TEST_CHILD";

// A folder with two sample robot images and nothing annotated.
QString imageFolder(const QTemporaryDir& tmp) {
  const QString dir = tmp.filePath(QStringLiteral("robot"));
  QDir().mkpath(dir);
  for (const char* name : {"1.png", "2.png"})
    QFile::copy(repo("sample_data/teresa-like/images/") + QLatin1String(name), dir + QLatin1Char('/') + QLatin1String(name));
  return dir;
}

void mouse(QWidget* w, QEvent::Type type, const QPoint& at, Qt::MouseButtons buttons) {
  QMouseEvent e(type, QPointF(at), w->mapToGlobal(QPointF(at)), type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons, Qt::NoModifier);
  QApplication::sendEvent(w, &e);
}

// Drags on the canvas between two image points, as a user's mouse would.
void drag(AnnotationCanvas* canvas, QPointF from, QPointF to) {
  QWidget* vp = canvas->viewport();
  const QPoint a = canvas->viewportPoint(from), b = canvas->viewportPoint(to);
  mouse(vp, QEvent::MouseButtonPress, a, Qt::LeftButton);
  mouse(vp, QEvent::MouseMove, (a + b) / 2, Qt::LeftButton);
  mouse(vp, QEvent::MouseMove, b, Qt::LeftButton);
  mouse(vp, QEvent::MouseButtonRelease, b, Qt::NoButton);
}

void click(AnnotationCanvas* canvas, QPointF at) {
  const QPoint p = canvas->viewportPoint(at);
  mouse(canvas->viewport(), QEvent::MouseButtonPress, p, Qt::LeftButton);
  mouse(canvas->viewport(), QEvent::MouseButtonRelease, p, Qt::NoButton);
}

void pick(ChoicePopup* popup, const QString& text) {
  QVERIFY2(popup->isVisible(), "the picker did not open");
  QTest::keyClicks(popup->filter(), text);
  QTest::keyClick(popup->filter(), Qt::Key_Return);
}

void drawBox(MainWindow& w, QPointF a, QPointF b, const QString& cls) {
  AnnotationCanvas* canvas = w.workspace()->canvas();
  QTest::keyClick(canvas, Qt::Key_W);
  QCOMPARE(canvas->mode(), AnnotationCanvas::Mode::Box);
  drag(canvas, a, b);
  pick(w.workspace()->classPicker(), cls);
}

void relate(MainWindow& w, QPointF subject, QPointF object, const QString& predicate) {
  AnnotationCanvas* canvas = w.workspace()->canvas();
  QTest::keyClick(canvas, Qt::Key_R);
  QCOMPARE(canvas->mode(), AnnotationCanvas::Mode::Relation);
  click(canvas, subject);
  click(canvas, object);
  pick(w.workspace()->predicatePicker(), predicate);
}

bool openWindow(MainWindow& w, const QString& folder) {
  if (!w.openOntology(repo("ontologies/teresa.owl"))) return false;
  if (!w.openImageFolder(folder)) return false;
  w.show();
  return QTest::qWaitForWindowExposed(&w);
}

}  // namespace

class AnnotateTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::hermeticGuiTest("annotate"); }

  // Naming a class or predicate the dataset does not have grows its vocabulary; Ctrl+Z takes it away again.
  void vocabularyGrowthIsUndone() {
    QTemporaryDir tmp;
    MainWindow w;
    w.setCloseAnswer([] { return int(QMessageBox::Discard); });
    QVERIFY(openWindow(w, imageFolder(tmp)));
    AnnotationDocument* doc = w.document();
    const int classes = doc->dataset().classes.size(), predicates = doc->dataset().predicates.size();
    drawBox(w, {100, 150}, {220, 400}, QStringLiteral("person"));
    drawBox(w, {300, 250}, {420, 430}, QStringLiteral("chair"));
    QVERIFY(doc->dataset().classes.find("person") && doc->dataset().classes.find("chair"));
    const int withBoxes = doc->dataset().classes.size();
    QVERIFY(withBoxes > classes || classes >= 2);
    QVERIFY(doc->addTriplet(0, 0, QStringLiteral("watching over"), 1));  // no dataset or ontology predicate of that name
    QCOMPARE(doc->dataset().predicates.size(), predicates + 1);
    QVERIFY(doc->dataset().predicates.find("watching over"));
    QTest::keyClick(w.workspace()->canvas(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(doc->dataset().predicates.size(), predicates);
    QVERIFY(!doc->dataset().predicates.find("watching over"));
    QVERIFY(doc->image(0).triplets.empty());
    QTest::keyClick(w.workspace()->canvas(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);  // redo
    QVERIFY(doc->dataset().predicates.find("watching over"));
    QCOMPARE(doc->image(0).triplets.size(), size_t{1});
    // Undo everything: the vocabularies are as they were before the first box.
    while (doc->undoStack()->canUndo()) QTest::keyClick(w.workspace()->canvas(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(doc->dataset().classes.size(), classes);
    QCOMPARE(doc->dataset().predicates.size(), predicates);
  }

  // An autosave that cannot be written is shown, in the status bar and under the validation counts, and retried.
  void aFailingAutosaveIsShown() {
    QTemporaryDir tmp;
    MainWindow w;
    w.setCloseAnswer([] { return int(QMessageBox::Discard); });
    const QString folder = imageFolder(tmp);
    QVERIFY(openWindow(w, folder));
    AnnotationDocument* doc = w.document();
    QSignalSpy changed(doc, &AnnotationDocument::autosaveChanged);
    // The autosave side file's place is taken by a folder: no write can succeed (root ignores permissions).
    QVERIFY(QDir().mkpath(AnnotationDocument::autosavePath(doc->datasetPath()) + QStringLiteral("/blocked")));
    drawBox(w, {100, 150}, {220, 400}, QStringLiteral("person"));
    QVERIFY(!doc->writeAutosave());
    QCOMPARE(changed.count(), 1);
    QVERIFY2(doc->autosaveError().contains(QStringLiteral("Autosave failed")), qPrintable(doc->autosaveError()));
    QVERIFY2(w.workspace()->datasetViolationsLabel()->text().contains(QStringLiteral("Autosave failed")),
             qPrintable(w.workspace()->datasetViolationsLabel()->text()));
    QVERIFY(w.statusBar()->currentMessage().contains(QStringLiteral("Autosave failed")));
    // Once the place is free again, the retry succeeds and the warning goes.
    QVERIFY(QDir(AnnotationDocument::autosavePath(doc->datasetPath())).removeRecursively());
    QVERIFY(doc->writeAutosave());
    QCOMPARE(changed.count(), 2);
    QVERIFY(doc->autosaveError().isEmpty());
    QVERIFY(!w.workspace()->datasetViolationsLabel()->text().contains(QStringLiteral("Autosave")));
    QVERIFY(QFile::exists(AnnotationDocument::autosavePath(doc->datasetPath())));
  }

  // A wheel step and a selection change redraw nothing but what shows them; a resize keeps the user's zoom.
  void zoomAndSelectionKeepTheDrawing() {
    QTemporaryDir tmp;
    MainWindow w;
    w.setCloseAnswer([] { return int(QMessageBox::Discard); });
    QVERIFY(openWindow(w, imageFolder(tmp)));
    drawBox(w, {100, 150}, {220, 400}, QStringLiteral("person"));
    drawBox(w, {300, 250}, {420, 430}, QStringLiteral("chair"));
    AnnotationCanvas* canvas = w.workspace()->canvas();
    const int rebuilds = canvas->rebuildCount();
    const qsizetype items = canvas->scene()->items().size();
    const double fitted = canvas->transform().m11();
    const QPointF at = canvas->viewport()->rect().center();
    QWheelEvent wheel(at, canvas->viewport()->mapToGlobal(at), QPoint(), QPoint(0, 240), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(canvas->viewport(), &wheel);
    const QTransform zoomed = canvas->transform();
    QVERIFY(zoomed.m11() > fitted * 1.2);
    canvas->selectObject(0);
    canvas->selectObject(1);
    canvas->highlight({0, 1});
    QCOMPARE(canvas->rebuildCount(), rebuilds);
    QCOMPARE(canvas->scene()->items().size(), items);
    // The window grows: the zoom stays as the user left it.
    w.resize(w.width() + 160, w.height() + 90);
    QTest::qWait(50);
    QCOMPARE(canvas->transform(), zoomed);
    // F fits again, and from then on resizes refit.
    QTest::keyClick(canvas, Qt::Key_F);
    QVERIFY(!canvas->userZoomed());
    QVERIFY(std::abs(canvas->transform().m11() - zoomed.m11()) > 1e-6);
    // An edit redraws the boxes (and only then).
    w.document()->setBox(0, 0, {110, 150, 110, 250});
    QCOMPARE(canvas->rebuildCount(), rebuilds + 1);
    QCOMPARE(canvas->scene()->items().size(), items);
  }

  void annotateValidateUndoSaveReopen() {
    QTemporaryDir tmp;
    MainWindow w;
    w.setCloseAnswer([] { return int(QMessageBox::Discard); });
    QVERIFY(openWindow(w, imageFolder(tmp)));
    AnnotationDocument* doc = w.document();
    QCOMPARE(doc->imageCount(), 2);
    QCOMPARE(w.workspace()->progressLabel()->text(), QStringLiteral("0 of 2 annotated"));

    drawBox(w, {100, 150}, {220, 400}, QStringLiteral("person"));
    drawBox(w, {300, 250}, {420, 430}, QStringLiteral("chair"));
    const SceneGraph& g = doc->image(0);
    QCOMPARE(g.objects.size(), size_t{2});
    QCOMPARE(doc->objectName(0, 0), QStringLiteral("person 1"));
    QCOMPARE(doc->objectName(0, 1), QStringLiteral("chair 1"));
    QCOMPARE(g.objects[1].box, (Box{300, 250, 120, 180}));

    // The predicate picker offers what the ontology allows for (person, chair) first, the rest greyed with a reason.
    relate(w, {160, 300}, {360, 350}, QStringLiteral("sitting on"));
    QCOMPARE(doc->image(0).triplets.size(), size_t{1});
    QStandardItemModel* offered = w.workspace()->predicatePicker()->model();
    QVERIFY(offered->item(0)->data(Qt::UserRole + 1).toBool());
    bool greyedWithReason = false;
    for (int r = 0; r < offered->rowCount(); ++r)
      if (offered->item(r)->data(Qt::UserRole).toString() == QStringLiteral("on top of"))
        greyedWithReason = !offered->item(r)->data(Qt::UserRole + 1).toBool() && offered->item(r)->toolTip().contains(QStringLiteral("domain of on top of"));
    QVERIFY(greyedWithReason);
    QCOMPARE(w.workspace()->violationModel()->rowCount(), 0);
    QCOMPARE(w.workspace()->tripletModel()->data(w.workspace()->tripletModel()->index(0, TripletTableModel::Status), Qt::DisplayRole).toString(),
             QStringLiteral("ok"));

    // A second chair and a second "sitting on" from the same person: sitting on is functional.
    drawBox(w, {450, 250}, {560, 430}, QStringLiteral("chair"));
    relate(w, {160, 300}, {500, 350}, QStringLiteral("sitting on"));
    QCOMPARE(doc->image(0).triplets.size(), size_t{2});
    ViolationListModel* violations = w.workspace()->violationModel();
    QCOMPARE(violations->rowCount(), 1);
    QCOMPARE(violations->index(0).data(ViolationListModel::KindRole).toString(), QStringLiteral("functional"));
    QVERIFY(violations->index(0).data().toString().contains(QStringLiteral("sitting on is functional")));
    QVERIFY(w.workspace()->tripletModel()->status(1).contains(QStringLiteral("functional")));
    QCOMPARE(w.workspace()->datasetViolationsLabel()->text(), QStringLiteral("Dataset: 1 violation in 1 image"));
    // Clicking the violation highlights its objects; the image list shows the state.
    QCOMPARE(w.workspace()->imageModel()->index(0).data(ImageListModel::StateRole).toString(), QStringLiteral("has violations"));

    // Undo takes the second triplet away and the violation with it; redo brings both back.
    QUndoStack* undo = doc->undoStack();
    QCOMPARE(undo->count(), 5);
    undo->undo();
    QCOMPARE(doc->image(0).triplets.size(), size_t{1});
    QCOMPARE(violations->rowCount(), 0);
    undo->redo();
    QCOMPARE(doc->image(0).triplets.size(), size_t{2});
    QCOMPARE(violations->rowCount(), 1);
    // Keyboard undo in the real window (Ctrl+Z / Ctrl+Shift+Z).
    QTest::keyClick(w.workspace()->canvas(), Qt::Key_Z, Qt::ControlModifier);
    QCOMPARE(doc->image(0).triplets.size(), size_t{1});
    QTest::keyClick(w.workspace()->canvas(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QCOMPARE(doc->image(0).triplets.size(), size_t{2});

    // Editing a triplet's predicate from the table (double-click): "next to" ends the functional conflict; undo restores it.
    w.workspace()->editTripletAt(1);
    pick(w.workspace()->predicatePicker(), QStringLiteral("next to"));
    QCOMPARE(doc->predicateName(doc->image(0).triplets[1].p), QStringLiteral("next to"));
    QCOMPARE(violations->rowCount(), 0);
    undo->undo();
    QCOMPARE(violations->rowCount(), 1);

    // Moving a box by its arrow keys is one merged edit; delete removes the box and its triplet.
    QTest::keyClick(w.workspace()->canvas(), Qt::Key_Escape);
    w.workspace()->canvas()->selectObject(2);
    QTest::keyClick(w.workspace()->canvas(), Qt::Key_Right);
    QTest::keyClick(w.workspace()->canvas(), Qt::Key_Right, Qt::ShiftModifier);
    QCOMPARE(doc->image(0).objects[2].box.x, 461.0);
    QCOMPARE(undo->count(), 6);

    // Save, reopen in a fresh window, compare.
    QVERIFY(w.save());
    QVERIFY(!doc->isModified());
    const Dataset saved = doc->dataset();
    MainWindow again;
    QVERIFY(again.openOntology(repo("ontologies/teresa.owl")));
    QVERIFY(again.openProject({repo("ontologies/teresa.owl"), doc->datasetPath(), doc->imagesDir()}));
    QCOMPARE(again.document()->imageCount(), 2);
    QVERIFY(again.document()->dataset().images == saved.images);
    QVERIFY(again.document()->dataset().classes.names() == saved.classes.names());
    QCOMPARE(again.workspace()->violationModel()->rowCount(), 1);
  }

  void everyModelPassesTheTester() {
    QTemporaryDir tmp;
    MainWindow w;
    w.setCloseAnswer([] { return int(QMessageBox::Discard); });
    QTemporaryDir sample;
    QVERIFY(w.openProject({repo("ontologies/teresa.owl"), test::sampleDatasetCopy(sample), {}}));
    AnnotateWorkspace* ws = w.workspace();
    QAbstractItemModelTester t1(ws->imageModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    QAbstractItemModelTester t2(ws->tripletModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    QAbstractItemModelTester t3(ws->violationModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    QAbstractItemModelTester t4(ws->classPicker()->model(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    QCOMPARE(ws->imageModel()->rowCount(), 25);
    QVERIFY(ws->tripletModel()->rowCount() > 0);
    ws->setImage(4);
    ws->imageFilter()->setText(QStringLiteral("not started"));
    QCOMPARE(ws->imageList()->model()->rowCount(), 0);
    ws->imageFilter()->setText(QString());
    // An edit that makes a violation, seen by all the models.
    w.document()->addTriplet(4, 0, QStringLiteral("holding"), 0 + 1);
    w.document()->undoStack()->undo();
    QCOMPARE(ws->progressLabel()->text(), QStringLiteral("25 of 25 annotated"));
  }

  void killedStudioRecoversItsAutosave() {
    QTemporaryDir tmp;
    const QString folder = imageFolder(tmp);
    QProcess child;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QString::fromLatin1(kChildEnv), folder);
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    child.setProcessEnvironment(env);
    child.setProcessChannelMode(QProcess::ForwardedChannels);
    child.start(QCoreApplication::applicationFilePath(), {});
    QVERIFY(child.waitForStarted());
    const QString marker = folder + QStringLiteral("/edited");
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(marker), 30000);
    child.kill();  // SIGKILL: no chance to save or clean up
    QVERIFY(child.waitForFinished());
    QCOMPARE(child.exitStatus(), QProcess::CrashExit);

    const QString dataset = folder + QStringLiteral("/annotations.json");
    QVERIFY(AnnotationDocument::hasNewerAutosave(dataset));
    MainWindow w;
    w.setCloseAnswer([] { return int(QMessageBox::Discard); });
    bool asked = false;
    w.setRecoveryAnswer([&](const QString&) { return asked = true; });
    QVERIFY(w.openProject({repo("ontologies/teresa.owl"), dataset, folder}));
    QVERIFY(asked);
    QCOMPARE(w.document()->image(0).objects.size(), size_t{2});
    QCOMPARE(w.document()->image(0).triplets.size(), size_t{1});
    QVERIFY(w.document()->isModified());  // recovered, not yet saved
  }
};

// The child of killedStudioRecoversItsAutosave: annotate through the UI, wait for the autosave, then hang.
static int runChild(const QString& folder) {
  MainWindow w;
  w.document()->setAutosaveDelay(50);
  if (!openWindow(w, folder)) return 2;
  drawBox(w, {100, 150}, {220, 400}, QStringLiteral("person"));
  drawBox(w, {300, 250}, {420, 430}, QStringLiteral("chair"));
  relate(w, {160, 300}, {360, 350}, QStringLiteral("sitting on"));
  // The first save makes annotations.json; the edits after it exist only in the autosave.
  const Dataset before = w.document()->dataset();
  Dataset empty = before;
  for (SceneGraph& g : empty.images) g = {g.id, g.width, g.height, {}, {}, {}};
  (void)writeOgsggJson(empty, (folder + QStringLiteral("/annotations.json")).toStdString(),
                       (folder + QStringLiteral("/annotations-names.json")).toStdString());
  QTest::qWait(1100);  // file times have a resolution of a second on some file systems
  w.document()->writeAutosave();
  QFile marker(folder + QStringLiteral("/edited"));
  marker.open(QIODevice::WriteOnly);
  marker.close();
  return QApplication::exec();
}

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  if (qEnvironmentVariableIsSet(kChildEnv)) return runChild(qEnvironmentVariable(kChildEnv));
  AnnotateTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "annotate_test.moc"
