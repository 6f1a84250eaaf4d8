// Issue 27: every defect a new annotator met in the studio's first hour, each driven as that user met it
// (real key and mouse events, offscreen) and checked on what the window then shows.

#include <atomic>
#include <chrono>
#include <map>
#include <set>
#include <thread>

#include <QAction>
#include <QChartView>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QGraphicsLineItem>
#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardItemModel>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QWheelEvent>

#include "core/detect/detector_labels.h"
#include "tests/widgets/gui_test_support.h"
#include "widgets/annotate/annotate_workspace.h"
#include "widgets/annotate/annotation_canvas.h"
#include "widgets/annotate/annotation_document.h"
#include "widgets/annotate/annotation_models.h"
#include "widgets/annotate/choice_popup.h"
#include "widgets/assist/assist_controller.h"
#include "widgets/predict/dataset_evaluation_view.h"
#include "widgets/predict/predict_panel.h"
#include "widgets/predict/prediction_runner.h"
#include "widgets/shell/key_sheet.h"
#include "widgets/shell/main_window.h"

using namespace ogsgg;

namespace {

QString sampleImage(const char* id) { return test::repoFile("sample_data/teresa-like/images/") + QLatin1String(id) + QStringLiteral(".png"); }

// A folder of copies of sample image 1 under the given file names.
QString folderOf(const QTemporaryDir& tmp, const QString& name, const QStringList& files) {
  const QString dir = tmp.filePath(name);
  QDir().mkpath(dir);
  for (const QString& f : files) QFile::copy(sampleImage("1"), dir + QLatin1Char('/') + f);
  return dir;
}

struct Studio {
  MainWindow w;
  explicit Studio() {
    w.setCloseAnswer([] { return int(QMessageBox::Discard); });
    w.predictPanel()->runner()->setDefaultModel(test::repoFile("resources/models/embedded.safetensors"), test::repoFile("resources/vectors/wordnet-250.vec"));
  }
  bool openFolder(const QString& dir) {
    if (!w.openOntology(test::repoFile("ontologies/teresa.owl")) || !w.openImageFolder(dir)) return false;
    return show();
  }
  bool openSample(const QTemporaryDir& tmp) {
    if (!w.openProject({test::repoFile("ontologies/teresa.owl"), test::sampleDatasetCopy(tmp), {}})) return false;
    return show();
  }
  bool show() {
    w.findChild<QDockWidget*>(QStringLiteral("predictDock"))->hide();
    w.resize(1700, 1200);
    w.show();
    w.activateWindow();
    if (!QTest::qWaitForWindowActive(&w)) return false;
    canvas()->fit();
    canvas()->setFocus();
    return true;
  }
  AnnotationCanvas* canvas() const { return w.workspace()->canvas(); }
  AnnotationDocument* doc() const { return w.document(); }
  ChoicePopup* classes() const { return w.workspace()->classPicker(); }
  ChoicePopup* predicates() const { return w.workspace()->predicatePicker(); }
  void key(Qt::Key k, Qt::KeyboardModifiers m = Qt::NoModifier) { QTest::keyClick(canvas(), k, m); }
  void click(QPointF at) { test::mouseClickAt(canvas()->viewport(), canvas()->viewportPoint(at)); }
  void drag(QPointF a, QPointF b) { test::mouseDrag(canvas()->viewport(), canvas()->viewportPoint(a), canvas()->viewportPoint(b)); }
  void type(ChoicePopup* popup, const QString& text, bool enter = true) {
    QTest::keyClicks(popup->filter(), text);
    if (enter) QTest::keyClick(popup->filter(), Qt::Key_Return);
  }
  void box(QPointF a, QPointF b, const QString& cls) {
    key(Qt::Key_W);
    drag(a, b);
    type(classes(), cls);
    key(Qt::Key_Escape);
  }
  // R, a click on each box's centre (image points), and the predicate picker left open.
  void startRelation(int s, int o) {
    key(Qt::Key_R);
    const SceneGraph& g = doc()->image(w.workspace()->currentImage());
    for (int k : {s, o}) {
      const Box& b = g.objects[static_cast<size_t>(k)].box;
      click({b.x + b.w / 2, b.y + b.h / 2});
    }
  }
  QStringList imageIdsShown() const {
    QStringList out;
    QAbstractItemModel* m = w.workspace()->imageList()->model();
    for (int r = 0; r < m->rowCount(); ++r) out << m->index(r, 0).data(ImageListModel::FilterRole).toString().section(QLatin1Char('\n'), 0, 0);
    return out;
  }
};

// Qt's "Ambiguous shortcut overload" (and any other warning) while a test runs, collected.
QStringList g_warnings;
void collectWarnings(QtMsgType type, const QMessageLogContext&, const QString& message) {
  if (type == QtWarningMsg) g_warnings << message;
}

// A detector that takes its time for every image and counts them.
class SlowDetector : public ObjectDetector {
 public:
  explicit SlowDetector(std::atomic<int>* images) : m_images(images) {}
  const std::vector<std::string>& classNames() const override { return m_names; }
  Result<std::vector<Detection>> detect(const cv::Mat&) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    ++*m_images;
    return std::vector<Detection>{{0, 0.9f, {10, 10, 50, 50}}};
  }

 private:
  std::vector<std::string> m_names{"chair"};
  std::atomic<int>* m_images;
};

}  // namespace

class FirstHourTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::hermeticGuiTest("first_hour"); }

  // 1. Every key has one owner; Ctrl+Shift+Z redoes, with no "ambiguous shortcut".
  void everyShortcutHasOneOwner() {
    QTemporaryDir tmp;
    Studio s;
    QVERIFY(s.openFolder(folderOf(tmp, QStringLiteral("one"), {QStringLiteral("1.png")})));
    std::map<QString, QStringList> owners;
    std::set<QAction*> seen;
    QList<QAction*> actions = s.w.findChildren<QAction*>();
    actions += s.canvas()->actions();
    for (QAction* a : actions) {
      if (!seen.insert(a).second) continue;
      for (const QKeySequence& k : a->shortcuts()) owners[k.toString()] << a->text();
    }
    QVERIFY(owners.size() > 20);
    for (const auto& [key, names] : owners) QVERIFY2(names.size() == 1, qPrintable(key + QStringLiteral(" belongs to ") + names.join(QStringLiteral(", "))));
    s.box({100, 150}, {220, 400}, QStringLiteral("person"));
    QCOMPARE(s.doc()->image(0).objects.size(), size_t{1});
    g_warnings.clear();
    const QtMessageHandler before = qInstallMessageHandler(collectWarnings);
    s.key(Qt::Key_Z, Qt::ControlModifier);
    const size_t undone = s.doc()->image(0).objects.size();
    s.key(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    qInstallMessageHandler(before);
    QCOMPARE(undone, size_t{0});
    QCOMPARE(s.doc()->image(0).objects.size(), size_t{1});
    QVERIFY2(g_warnings.isEmpty(), qPrintable(g_warnings.join(QStringLiteral("; "))));
  }

  // 2. Esc cancels the class and predicate pickers (the canvas stays in its mode); Esc closes the key list, which goes with the window.
  void escapeCancelsPickersAndTheKeyList() {
    QTemporaryDir tmp;
    Studio s;
    QVERIFY(s.openFolder(folderOf(tmp, QStringLiteral("one"), {QStringLiteral("1.png")})));
    s.key(Qt::Key_W);
    s.drag({100, 150}, {220, 400});
    QVERIFY(s.classes()->isVisible());
    QTest::keyClick(s.classes()->filter(), Qt::Key_Escape);
    QVERIFY(!s.classes()->isVisible());
    QCOMPARE(s.canvas()->mode(), AnnotationCanvas::Mode::Box);
    QVERIFY(s.doc()->image(0).objects.empty());
    s.drag({100, 150}, {220, 400});
    s.type(s.classes(), QStringLiteral("person"));
    s.drag({300, 250}, {420, 430});
    s.type(s.classes(), QStringLiteral("chair"));
    s.startRelation(0, 1);
    QVERIFY(s.predicates()->isVisible());
    QTest::keyClick(s.predicates()->filter(), Qt::Key_Escape);
    QVERIFY(!s.predicates()->isVisible());
    QCOMPARE(s.canvas()->mode(), AnnotationCanvas::Mode::Relation);
    QVERIFY(s.doc()->image(0).triplets.empty());
    // The key list: F1 opens it, Esc closes it; open when the window closes, it closes too.
    s.key(Qt::Key_F1);
    QVERIFY(s.w.shortcutSheet() && s.w.shortcutSheet()->isVisible());
    QVERIFY(QTest::qWaitForWindowActive(s.w.shortcutSheet()));
    QTest::keyClick(s.w.shortcutSheet()->findChild<QTextBrowser*>(), Qt::Key_Escape);  // the sheet has the keyboard
    QVERIFY(!s.w.shortcutSheet()->isVisible());
    s.key(Qt::Key_F1);
    QVERIFY(s.w.shortcutSheet()->isVisible());
    QVERIFY(s.w.close());
    QVERIFY(!s.w.shortcutSheet()->isVisible());
    // Nothing keeps the studio running: no window of it is left open (the sheet was one, left open, before).
    for (QWidget* top : QApplication::topLevelWidgets()) QVERIFY2(!top->isVisible(), qPrintable(top->objectName() + top->windowTitle()));
  }

  // 3. The picker's reasons and the confirmation name the objects as the validation panel does (cup 1 → chair 2).
  void refusalsNameTheRightObjects() {
    QTemporaryDir tmp;
    Studio s;
    QVERIFY(s.openFolder(folderOf(tmp, QStringLiteral("one"), {QStringLiteral("1.png")})));
    s.box({50, 50}, {150, 150}, QStringLiteral("chair"));
    s.box({300, 250}, {420, 430}, QStringLiteral("chair"));
    s.box({200, 60}, {240, 100}, QStringLiteral("cup"));
    QString asked;
    s.w.workspace()->setConfirmRefused([&](const QString&, const QString& reason) {
      asked = reason;
      return AnnotateWorkspace::RefusedAnswer::Create;
    });
    s.startRelation(2, 1);
    QString greyed;
    QStandardItemModel* m = s.predicates()->model();
    for (int r = 0; r < m->rowCount(); ++r)
      if (m->item(r)->data(ChoicePopup::TextRole).toString() == QStringLiteral("sitting on")) greyed = m->item(r)->toolTip();
    QVERIFY2(greyed.startsWith(QStringLiteral("cup 1 sitting on chair 2:")), qPrintable(greyed));
    s.type(s.predicates(), QStringLiteral("sitting on"));
    QVERIFY2(asked.startsWith(QStringLiteral("cup 1 sitting on chair 2:")), qPrintable(asked));
    QCOMPARE(s.doc()->image(0).triplets.size(), size_t{1});
    QVERIFY(s.w.workspace()->violationModel()->index(0).data().toString().contains(QStringLiteral("cup 1 sitting on chair 2")));
  }

  // 4. The suggestion under review is said in the review line, with its score, and its two boxes are outlined; no label covers another.
  void theSuggestionUnderReviewStandsOut() {
    QTemporaryDir tmp;
    Studio s;
    s.w.assist()->setSuggestionModel(test::repoFile("resources/models/robot-assist.safetensors"), test::repoFile("resources/vectors/wordnet-250.vec"));
    QVERIFY(s.openSample(tmp));
    s.w.workspace()->setImage(2);  // sample image 3: 12 objects, nested ones among them
    // Its annotation gone (Ctrl+A would be the user's way; the document's edit is the set-up here), the boxes kept.
    SceneGraph boxes = s.doc()->image(2);
    while (!s.doc()->image(2).triplets.empty()) s.doc()->removeTriplet(2, 0);
    s.key(Qt::Key_S);
    QTRY_VERIFY_WITH_TIMEOUT(!s.w.assist()->isSuggesting() && !s.w.assist()->suggestions().empty(), 30000);
    const QLabel* line = s.w.workspace()->reviewLine();
    QVERIFY(line->isVisible());
    const Suggestion first = s.w.assist()->suggestions().front();
    const QString named = s.doc()->objectName(2, first.triplet.s) + QLatin1Char(' ') + s.doc()->predicateName(first.triplet.p) + QLatin1Char(' ') +
                          s.doc()->objectName(2, first.triplet.o);
    QVERIFY2(line->text().startsWith(QStringLiteral("Suggestion 1 of ")) && line->text().contains(named) &&
                 line->text().contains(QStringLiteral("score %1").arg(static_cast<double>(first.score), 0, 'f', 2)),
             qPrintable(line->text() + QStringLiteral(" / ") + named));
    s.key(Qt::Key_Tab);
    const Suggestion second = s.w.assist()->suggestions().at(1);
    QVERIFY2(line->text().startsWith(QStringLiteral("Suggestion 2 of ")) && line->text().contains(s.doc()->objectName(2, second.triplet.s)), qPrintable(line->text()));
    // Its boxes are outlined (4 px, the suggestion's colour) on top of everything else of the review.
    int frames = 0;
    for (QGraphicsItem* item : s.canvas()->scene()->items())
      if (auto* r = dynamic_cast<QGraphicsRectItem*>(item); r && r->pen().widthF() == 4.0) {
        const Box& sb = boxes.objects[static_cast<size_t>(second.triplet.s)].box;
        const Box& ob = boxes.objects[static_cast<size_t>(second.triplet.o)].box;
        const QRectF want[] = {QRectF(sb.x, sb.y, sb.w, sb.h).adjusted(-2, -2, 2, 2), QRectF(ob.x, ob.y, ob.w, ob.h).adjusted(-2, -2, 2, 2)};
        if (r->rect() == want[0] || r->rect() == want[1]) ++frames;
      }
    QCOMPARE(frames, 2);
    // Object labels, arrow labels and the review's labels: none covers another.
    const std::vector<QRectF> labels = s.canvas()->labelRects();
    QVERIFY(labels.size() > 12);
    for (size_t i = 0; i < labels.size(); ++i)
      for (size_t j = i + 1; j < labels.size(); ++j)
        QVERIFY2(!labels[i].intersects(labels[j]), qPrintable(QStringLiteral("labels %1 and %2 overlap").arg(i).arg(j)));
  }

  // 4. An arrow between nested boxes (a cup on a table) leaves the inner box: it ends on the outer box's edge.
  void arrowsBetweenNestedBoxesLeaveTheInnerBox() {
    QTemporaryDir tmp;
    Studio s;
    QVERIFY(s.openFolder(folderOf(tmp, QStringLiteral("one"), {QStringLiteral("1.png")})));
    s.box({100, 200}, {500, 420}, QStringLiteral("table"));
    s.box({200, 250}, {240, 290}, QStringLiteral("cup"));
    QVERIFY(s.doc()->addTriplet(0, 1, QStringLiteral("on top of"), 0));
    const QGraphicsLineItem* arrow = nullptr;
    for (QGraphicsItem* item : s.canvas()->scene()->items())
      if (auto* l = dynamic_cast<QGraphicsLineItem*>(item); l && l->toolTip() == QStringLiteral("cup 1 on top of table 1")) arrow = l;
    QVERIFY(arrow);
    QCOMPARE(arrow->line().p1(), QPointF(220, 270));  // the cup's centre
    QCOMPARE(arrow->line().p2(), QPointF(220, 200));  // the table's nearest edge, above the cup
  }

  // 5. Clicking again on one spot cycles through the boxes under it (smallest first); two identical boxes are both reachable; the object list selects.
  void coveredAndIdenticalBoxesAreReachable() {
    QTemporaryDir tmp;
    Studio s;
    QVERIFY(s.openFolder(folderOf(tmp, QStringLiteral("one"), {QStringLiteral("1.png")})));
    s.box({100, 100}, {500, 420}, QStringLiteral("table"));
    s.box({200, 200}, {300, 300}, QStringLiteral("paper"));
    s.box({200, 200}, {300, 300}, QStringLiteral("pen"));
    QCOMPARE(s.doc()->image(0).objects.size(), size_t{3});
    std::vector<int> picked;
    for (int i = 0; i < 4; ++i) {
      s.click({250, 250});
      picked.push_back(s.canvas()->selectedObject());
    }
    QCOMPARE(picked, (std::vector<int>{1, 2, 0, 1}));
    // A click elsewhere, then back: the smallest again.
    s.click({120, 120});
    QCOMPARE(s.canvas()->selectedObject(), 0);
    s.click({250, 250});
    QCOMPARE(s.canvas()->selectedObject(), 1);
    // The object list, docked: class and number, a click selects on the canvas.
    QListView* list = s.w.workspace()->objectList();
    QVERIFY(list->isVisible());
    QCOMPARE(list->model()->rowCount(), 3);
    QCOMPARE(list->model()->index(2, 0).data().toString(), QStringLiteral("pen 1"));
    test::mouseClickAt(list->viewport(), list->visualRect(list->model()->index(2, 0)).center());
    QCOMPARE(s.canvas()->selectedObject(), 2);
    // A relation between the two identical boxes: the first click picks paper, the second (same spot) cycles to pen,
    // and pen's object is the table under it, picked from the list.
    s.key(Qt::Key_R);
    s.click({250, 250});
    s.click({250, 250});
    QCOMPARE(s.canvas()->pendingSubject(), 2);
    test::mouseClickAt(list->viewport(), list->visualRect(list->model()->index(0, 0)).center());
    QVERIFY(s.predicates()->isVisible());
    s.type(s.predicates(), QStringLiteral("on top of"));
    QCOMPARE(s.doc()->image(0).triplets.size(), size_t{1});
    QCOMPARE(s.doc()->image(0).triplets[0].s, 2);
    QCOMPARE(s.doc()->image(0).triplets[0].o, 0);
  }

  // 6. The wheel zooms about the cursor: the image point under it stays under it, in and out, at the middle and near an edge.
  void wheelZoomKeepsThePointUnderTheCursor() {
    QTemporaryDir tmp;
    Studio s;
    QVERIFY(s.openFolder(folderOf(tmp, QStringLiteral("one"), {QStringLiteral("1.png")})));
    QWidget* vp = s.canvas()->viewport();
    for (const QPointF image : {QPointF(420, 300), QPointF(600, 60), QPointF(30, 450)}) {
      for (int delta : {240, 240, -120}) {
        const QPoint at = s.canvas()->viewportPoint(image);
        const QPointF before = s.canvas()->mapToScene(at);
        QWheelEvent wheel(at, vp->mapToGlobal(QPointF(at)), QPoint(), QPoint(0, delta), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(vp, &wheel);
        const QPointF after = s.canvas()->mapToScene(at);
        const double pixel = 1.5 / s.canvas()->transform().m11();  // an image pixel and a half, at this zoom
        QVERIFY2(QLineF(before, after).length() <= std::max(pixel, 1.5),
                 qPrintable(QStringLiteral("(%1, %2) moved to (%3, %4)").arg(before.x()).arg(before.y()).arg(after.x()).arg(after.y())));
      }
      s.key(Qt::Key_F);
    }
  }

  // 7. The image filter matches ids and states, not the counts, and never changes the image shown.
  void theImageFilterNeverMovesTheImage() {
    QTemporaryDir tmp;
    Studio s;
    QVERIFY(s.openSample(tmp));
    s.w.workspace()->setImage(4);
    QLineEdit* filter = s.w.workspace()->imageFilter();
    QTest::keyClicks(filter, QStringLiteral("7"));
    QCOMPARE(s.imageIdsShown(), (QStringList{QStringLiteral("7"), QStringLiteral("17")}));
    QCOMPARE(s.w.workspace()->currentImage(), 4);  // image 5 stays, hidden from the list
    QTest::keyClick(filter, Qt::Key_Backspace);
    QTest::keyClicks(filter, QStringLiteral("2"));
    QCOMPARE(s.w.workspace()->currentImage(), 4);
    QCOMPARE(s.imageIdsShown().size(), 8);  // 2, 12, 20, 21, ..., 25
    // Picking one in the filtered list changes the image.
    QListView* list = s.w.workspace()->imageList();
    test::mouseClickAt(list->viewport(), list->visualRect(list->model()->index(1, 0)).center());
    QCOMPARE(s.doc()->image(s.w.workspace()->currentImage()).id, std::string("12"));
    // States: every sample image is annotated, none has violations at first.
    filter->clear();
    QTest::keyClicks(filter, QStringLiteral("annotated"));
    QCOMPARE(s.imageIdsShown().size(), 25);
    filter->clear();
    QTest::keyClicks(filter, QStringLiteral("not started"));
    QCOMPARE(s.imageIdsShown().size(), 0);
    QCOMPARE(s.doc()->image(s.w.workspace()->currentImage()).id, std::string("12"));
  }

  // 8. Natural order: 1, 2, 10, 11, 100 in the list and for Page Down.
  void imagesComeInNaturalOrder() {
    QTemporaryDir tmp;
    Studio s;
    QVERIFY(s.openFolder(folderOf(tmp, QStringLiteral("many"),
                                  {QStringLiteral("100.png"), QStringLiteral("10.png"), QStringLiteral("2.png"), QStringLiteral("1.png"), QStringLiteral("11.png")})));
    QCOMPARE(s.imageIdsShown(), (QStringList{QStringLiteral("1"), QStringLiteral("2"), QStringLiteral("10"), QStringLiteral("11"), QStringLiteral("100")}));
    s.w.workspace()->setImage(1);
    s.key(Qt::Key_PageDown);
    QCOMPARE(s.doc()->image(s.w.workspace()->currentImage()).id, std::string("10"));
  }

  // 9. An unreadable file never blocks a folder; the banner says which and why, and goes once something opens cleanly;
  //    a dataset whose images are not found says where it looked.
  void badImagesAreListedNotBlocking() {
    QTemporaryDir tmp;
    Studio s;
    const QString dir = folderOf(tmp, QStringLiteral("mixed"), {QStringLiteral("1.png"), QStringLiteral("3.png"), QStringLiteral("3.jpg")});
    QFile bad(dir + QStringLiteral("/2.png"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("this is not a PNG");
    bad.close();
    QVERIFY(s.openFolder(dir));
    QCOMPARE(s.doc()->imageCount(), 2);
    auto* banner = s.w.findChild<QLabel*>(QStringLiteral("errorBanner"));
    QVERIFY(banner->isVisible());
    QVERIFY2(banner->text().contains(QStringLiteral("2 files left out")) && banner->text().contains(QStringLiteral("2.png: cannot be read as an image")) &&
                 banner->text().contains(QStringLiteral("has the image id \"3\" of")),
             qPrintable(banner->text()));
    QVERIFY(s.w.openImageFolder(folderOf(tmp, QStringLiteral("clean"), {QStringLiteral("1.png")})));
    QVERIFY(!banner->isVisible());
    // A dataset without its images: the banner and the canvas say where the studio looked.
    QTemporaryDir sample;
    const QString dataset = test::sampleDatasetCopy(sample);
    QVERIFY(s.w.openProject({test::repoFile("ontologies/teresa.owl"), dataset, tmp.filePath(QStringLiteral("nowhere"))}));
    QVERIFY(banner->isVisible());
    QVERIFY2(banner->text().contains(QStringLiteral("25 of 25 images have no file in ") + tmp.filePath(QStringLiteral("nowhere"))), qPrintable(banner->text()));
    QVERIFY2(s.canvas()->missingImageText().contains(tmp.filePath(QStringLiteral("nowhere"))), qPrintable(s.canvas()->missingImageText()));
  }

  // 10. "Don't ask again for this predicate" holds for that predicate only; Cancel creates nothing.
  void dontAskAgainIsPerPredicate() {
    QTemporaryDir tmp;
    Studio s;
    QVERIFY(s.openFolder(folderOf(tmp, QStringLiteral("one"), {QStringLiteral("1.png")})));
    s.box({50, 50}, {150, 150}, QStringLiteral("chair"));
    s.box({200, 60}, {240, 100}, QStringLiteral("cup"));
    s.box({300, 60}, {340, 100}, QStringLiteral("cup"));
    QStringList asked;
    AnnotateWorkspace::RefusedAnswer answer = AnnotateWorkspace::RefusedAnswer::Cancel;
    s.w.workspace()->setConfirmRefused([&](const QString& predicate, const QString&) {
      asked << predicate;
      return answer;
    });
    s.startRelation(1, 0);
    s.type(s.predicates(), QStringLiteral("sitting on"));
    QVERIFY(s.doc()->image(0).triplets.empty());  // cancelled
    answer = AnnotateWorkspace::RefusedAnswer::CreateAndStopAsking;
    s.startRelation(1, 0);
    s.type(s.predicates(), QStringLiteral("sitting on"));
    QCOMPARE(s.doc()->image(0).triplets.size(), size_t{1});
    answer = AnnotateWorkspace::RefusedAnswer::Cancel;
    s.startRelation(2, 0);
    s.type(s.predicates(), QStringLiteral("sitting on"));  // not asked again: created
    QCOMPARE(s.doc()->image(0).triplets.size(), size_t{2});
    s.startRelation(2, 0);
    s.type(s.predicates(), QStringLiteral("holding"));  // another predicate: asked, and cancelled
    QCOMPARE(s.doc()->image(0).triplets.size(), size_t{2});
    QCOMPARE(asked, (QStringList{QStringLiteral("sitting on"), QStringLiteral("sitting on"), QStringLiteral("holding")}));
  }

  // 11. The pickers rank what the letters start first, then word starts, then inner matches.
  void pickersRankPrefixesFirst() {
    QTemporaryDir tmp;
    Studio s;
    QVERIFY(s.openFolder(folderOf(tmp, QStringLiteral("one"), {QStringLiteral("1.png")})));
    s.box({100, 150}, {220, 400}, QStringLiteral("person"));
    s.box({300, 250}, {420, 430}, QStringLiteral("chair"));
    s.startRelation(0, 1);
    s.type(s.predicates(), QStringLiteral("on"), false);
    QStringList shown = s.predicates()->shown();
    QVERIFY2(shown.indexOf(QStringLiteral("on top of")) == 0 && shown.indexOf(QStringLiteral("sitting on")) < shown.indexOf(QStringLiteral("in front of")),
             qPrintable(shown.join(QStringLiteral(", "))));
    QTest::keyClick(s.predicates()->filter(), Qt::Key_Backspace);
    QTest::keyClick(s.predicates()->filter(), Qt::Key_Backspace);
    s.type(s.predicates(), QStringLiteral("in"), false);
    shown = s.predicates()->shown();
    QVERIFY2(shown.indexOf(QStringLiteral("in front of")) == 0 && shown.contains(QStringLiteral("behind")), qPrintable(shown.join(QStringLiteral(", "))));
    QTest::keyClick(s.predicates()->filter(), Qt::Key_Escape);
    // The class picker: "ta" starts table; a class found only by its hierarchy path comes last.
    s.key(Qt::Key_W);
    s.drag({500, 100}, {600, 200});
    s.type(s.classes(), QStringLiteral("ta"), false);
    shown = s.classes()->shown();
    QVERIFY2(!shown.isEmpty() && shown.front() == QStringLiteral("table"), qPrintable(shown.join(QStringLiteral(", "))));
    QTest::keyClick(s.classes()->filter(), Qt::Key_Escape);
  }

  // 12. The predicate picker warns, before the triplet exists, of a functional conflict with one already annotated.
  void thePickerWarnsOfAConflictBeforehand() {
    QTemporaryDir tmp;
    Studio s;
    QVERIFY(s.openFolder(folderOf(tmp, QStringLiteral("one"), {QStringLiteral("1.png")})));
    s.box({100, 150}, {220, 400}, QStringLiteral("person"));
    s.box({300, 250}, {420, 430}, QStringLiteral("chair"));
    s.box({450, 250}, {560, 430}, QStringLiteral("chair"));
    s.startRelation(0, 1);
    s.type(s.predicates(), QStringLiteral("sitting on"));
    s.startRelation(0, 2);
    QString warning;
    QStandardItemModel* m = s.predicates()->model();
    for (int r = 0; r < m->rowCount(); ++r)
      if (m->item(r)->data(ChoicePopup::TextRole).toString() == QStringLiteral("sitting on")) warning = m->item(r)->data(ChoicePopup::WarningRole).toString();
    QVERIFY2(warning.contains(QStringLiteral("functional")) && warning.contains(QStringLiteral("chair 1")) && warning.contains(QStringLiteral("chair 2")),
             qPrintable(warning));
    QTest::keyClick(s.predicates()->filter(), Qt::Key_Escape);
    QCOMPARE(s.doc()->image(0).triplets.size(), size_t{1});
  }

  // 13. The dataset evaluation pane gives its report room, and a cancelled run says so instead of leaving the old result.
  void aCancelledEvaluationSaysSo() {
    QTemporaryDir tmp;
    Studio s;
    QVERIFY(s.openSample(tmp));
    s.w.findChild<QDockWidget*>(QStringLiteral("predictDock"))->show();
    DatasetEvaluationView* eval = s.w.predictPanel()->datasetEvaluation();
    QSignalSpy done(eval, &DatasetEvaluationView::evaluated), cancelled(eval, &DatasetEvaluationView::cancelled);
    eval->evaluate();
    QVERIFY(done.wait(120000));
    QVERIFY2(eval->reportView()->toPlainText().contains(QStringLiteral("R@")), qPrintable(eval->reportView()->toPlainText().left(600)));
    eval->evaluate();
    eval->cancel();
    QTRY_VERIFY_WITH_TIMEOUT(cancelled.count() == 1, 60000);
    QVERIFY(eval->report().isEmpty());
    QVERIFY2(eval->reportView()->toPlainText().contains(QStringLiteral("cancelled")), qPrintable(eval->reportView()->toPlainText()));
    QVERIFY(eval->reportView()->minimumWidth() >= 500 && eval->chartView()->minimumWidth() >= 340);
  }

  // 14. Recent Projects: one entry per dataset however its path was spelled, and the entry says where it is.
  void recentProjectsSayWhichFile() {
    QTemporaryDir tmp;
    Studio s;
    QSettings().remove(QStringLiteral("recentProjects"));
    const QString dataset = test::sampleDatasetCopy(tmp);
    QVERIFY(s.w.openProject({test::repoFile("ontologies/teresa.owl"), dataset, {}}));
    const QString roundabout = QFileInfo(dataset).path() + QStringLiteral("/../teresa-like/./") + QFileInfo(dataset).fileName();
    QVERIFY(s.w.openProject({test::repoFile("ontologies/teresa.owl"), roundabout, {}}));
    QMenu* recent = nullptr;
    for (QMenu* m : s.w.findChildren<QMenu*>())
      if (m->title() == QStringLiteral("&Recent Projects")) recent = m;
    QVERIFY(recent);
    QCOMPARE(recent->actions().size(), 1);
    const QString folder = QFileInfo(QFileInfo(dataset).canonicalFilePath()).absolutePath();
    QVERIFY2(recent->actions().front()->text().contains(folder), qPrintable(recent->actions().front()->text()));
    QVERIFY(recent->actions().front()->toolTip().contains(QFileInfo(dataset).canonicalFilePath()));
  }

  // 15. The new box is drawn while its class is picked; counts agree with their nouns; Import Proposals is in the File menu.
  void smallThings() {
    QTemporaryDir tmp;
    Studio s;
    QVERIFY(s.openFolder(folderOf(tmp, QStringLiteral("one"), {QStringLiteral("1.png")})));
    const int items = static_cast<int>(s.canvas()->scene()->items().size());
    s.key(Qt::Key_W);
    s.drag({100, 150}, {220, 400});
    QVERIFY(s.classes()->isVisible());
    bool drawn = false;
    for (QGraphicsItem* item : s.canvas()->scene()->items())
      if (auto* r = dynamic_cast<QGraphicsRectItem*>(item); r && r->pen().style() == Qt::DashLine && std::abs(r->rect().x() - 100) <= 1 &&
                                                            std::abs(r->rect().width() - 120) <= 2 && std::abs(r->rect().height() - 250) <= 2)
        drawn = true;
    QVERIFY(drawn);
    QTest::keyClick(s.classes()->filter(), Qt::Key_Escape);
    QCOMPARE(static_cast<int>(s.canvas()->scene()->items().size()), items);  // gone with the picker
    s.drag({100, 150}, {220, 400});
    s.type(s.classes(), QStringLiteral("person"));
    s.drag({300, 250}, {420, 430});
    s.type(s.classes(), QStringLiteral("chair"));
    s.drag({450, 250}, {560, 430});
    s.type(s.classes(), QStringLiteral("chair"));
    s.startRelation(0, 1);
    s.type(s.predicates(), QStringLiteral("sitting on"));
    s.startRelation(0, 2);
    s.type(s.predicates(), QStringLiteral("sitting on"));
    QCOMPARE(s.w.workspace()->datasetViolationsLabel()->text(), QStringLiteral("Dataset: 1 violation in 1 image"));
    const QString row = s.w.workspace()->imageModel()->index(0).data().toString();
    QVERIFY2(row.contains(QStringLiteral("3 objects, 2 triplets, 1 violation")) && !row.contains(QStringLiteral("violations")), qPrintable(row));
    QMenu* file = s.w.menuBar()->actions().front()->menu();
    QStringList entries;
    for (QAction* a : file->actions()) entries << a->text();
    for (const char* e : {"Import &Proposals...", "Open &Detector...", "Open Su&ggestion Model..."})
      QVERIFY2(entries.contains(QString::fromUtf8(e)), qPrintable(entries.join(QStringLiteral(", "))));
  }

  // 16. A prediction that comes back after its image was edited, or after another dataset opened, is not shown;
  //     models load off the UI thread; a new detector during Shift+D does not wait for the running detection.
  void lateResultsAreNeverShownAsCurrent() {
    QTemporaryDir tmp, other;
    Studio s;
    QVERIFY(s.openSample(tmp));
    PredictionRunner* runner = s.w.predictPanel()->runner();
    QSignalSpy loaded(runner, &PredictionRunner::modelLoaded);
    s.key(Qt::Key_F5);
    QVERIFY(runner->isLoading());  // the model loads in a worker; the prediction follows
    QVERIFY(loaded.wait(30000));
    QTRY_VERIFY_WITH_TIMEOUT(!runner->isPredicting(), 30000);
    QVERIFY(runner->scores(0));
    // Predict again and move a box before the result is back: the result is dropped.
    s.key(Qt::Key_F5);
    QVERIFY(runner->isPredicting());
    s.canvas()->selectObject(0);
    s.key(Qt::Key_Right);
    QTRY_VERIFY_WITH_TIMEOUT(!runner->isPredicting(), 30000);
    QTest::qWait(20);
    QVERIFY(!runner->scores(0));
    QVERIFY(!s.w.predictPanel()->comparison());
    // Predict, then open another dataset before the result is back.
    s.key(Qt::Key_F5);
    QVERIFY(s.w.openProject({test::repoFile("ontologies/teresa.owl"), test::sampleDatasetCopy(other), {}}));
    QTRY_VERIFY_WITH_TIMEOUT(!runner->isPredicting(), 30000);
    QTest::qWait(20);
    QVERIFY(!runner->scores(0));
    // Shift+D with a slow detector, then another detector: nothing waits for the 25 images of the first.
    std::atomic<int> first{0}, second{0};
    AssistController* assist = s.w.assist();
    assist->setDetector(std::make_shared<SlowDetector>(&first), DetectorLabels::identity({"chair"}));
    s.key(Qt::Key_D, Qt::ShiftModifier);
    QTRY_VERIFY_WITH_TIMEOUT(first.load() >= 1, 10000);
    assist->setDetector(std::make_shared<SlowDetector>(&second), DetectorLabels::identity({"chair"}));
    QVERIFY2(first.load() < 5, qPrintable(QStringLiteral("%1 images detected before the new detector took over").arg(first.load())));
    QSignalSpy finished(assist, &AssistController::detectionFinished);
    QTest::qWait(500);
    QCOMPARE(finished.count(), 0);  // the cancelled run reports nothing
    QVERIFY(first.load() < 5);       // and stopped after the image in hand
    // Loading a detector happens in a worker: a file that is not one fails there, and says so.
    QSignalSpy failed(assist, &AssistController::failed);
    assist->loadDetector(tmp.filePath(QStringLiteral("none.cfg")), tmp.filePath(QStringLiteral("none.weights")), tmp.filePath(QStringLiteral("none.names")), {}, {});
    QVERIFY(assist->isLoading());
    QVERIFY(failed.wait(10000));
    QVERIFY(failed.front().front().toString().contains(QStringLiteral("none")));
  }

  // 17. At close the views go first and the document last.
  void theDocumentOutlivesItsViews() {
    QTemporaryDir tmp;
    QPointer<AnnotationCanvas> canvas;
    QPointer<QListView> objects;
    bool viewsGoneFirst = false;
    {
      Studio s;
      QVERIFY(s.openSample(tmp));
      s.w.findChild<QDockWidget*>(QStringLiteral("undoDock"))->show();
      canvas = s.canvas();
      objects = s.w.workspace()->objectList();
      s.doc()->removeTriplet(0, 0);  // something on the undo stack its view shows
      QObject::connect(s.doc(), &QObject::destroyed, [&] { viewsGoneFirst = canvas.isNull() && objects.isNull(); });
      s.w.predictPanel()->datasetEvaluation()->evaluate();  // a worker running at close
    }
    QVERIFY(viewsGoneFirst);
  }
};

QTEST_MAIN(FirstHourTest)
#include "first_hour_test.moc"
