// Two sample images, each annotated from empty twice through the real widgets, counting every user action
// (key press, click, drag): by hand (W, drag, class; R, click, click, predicate), and with assistance (D: a
// detector's proposals, accepted with Enter, relabelled with C, rejected with X; S: the network's
// suggestions, accepted with Enter (or V, the other way round), rejected with X; by hand what is still
// missing). The user acts on what the window shows: which proposal or suggestion is under review is read
// from the review line over the canvas, never from the controller, and a box covered by smaller ones is
// reached by clicking again on the same spot (or, when no spot of it is free, in the object list), each
// click counted. Both ways must give the image's ground truth, triplet for triplet. Also: the UI thread never
// blocks for long while models load, detection runs and the network suggests.

#include <cstdio>
#include <map>
#include <set>

#include <QDockWidget>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include "core/detect/detector_labels.h"
#include "core/scene/formats/ogsgg_json.h"
#include "tests/support/darknet_writer.h"
#include "tests/support/test_files.h"
#include "tests/widgets/gui_test_support.h"
#include "widgets/annotate/annotate_workspace.h"
#include "widgets/annotate/annotation_canvas.h"
#include "widgets/annotate/annotation_document.h"
#include "widgets/annotate/choice_popup.h"
#include "widgets/assist/assist_controller.h"
#include "widgets/predict/predict_panel.h"
#include "widgets/predict/prediction_runner.h"
#include "widgets/shell/main_window.h"

using namespace ogsgg;

namespace {

const char* kImages[] = {"3", "7"};  // 12 objects and 26 triplets; 10 and 15
constexpr float kObjectness = 0.0f;  // the UI test's detector: about 29 proposals per image, as a real one gives

// Proposes the image's annotated boxes with a detector's kind of mistakes: one box of the wrong class, one
// missed, one spurious; confidences falling from 0.95.
class NoisyDetector : public ObjectDetector {
 public:
  NoisyDetector(const Dataset& truth, const SceneGraph& image) : m_names(truth.classes.names()) {
    for (size_t i = 0; i < image.objects.size(); ++i) {
      if (i == 1) continue;  // missed
      int label = image.objects[i].cls;
      if (i == 0) label = (label + 1) % static_cast<int>(m_names.size());  // the wrong class
      m_found.push_back({label, 0.95f - 0.02f * static_cast<float>(i), image.objects[i].box});
    }
    m_found.push_back({0, 0.35f, {500, 20, 40, 40}});  // nothing there
  }
  const std::vector<std::string>& classNames() const override { return m_names; }
  Result<std::vector<Detection>> detect(const cv::Mat&) override { return m_found; }

 private:
  std::vector<std::string> m_names;
  std::vector<Detection> m_found;
};

// The user: every key press, click and drag goes through here and is counted.
struct User {
  MainWindow& w;
  int actions = 0;
  AnnotationCanvas* canvas() const { return w.workspace()->canvas(); }
  AnnotationDocument* doc() const { return w.document(); }

  void key(Qt::Key k, Qt::KeyboardModifiers m = Qt::NoModifier) {
    QTest::keyClick(canvas(), k, m);
    ++actions;
  }
  void drag(QPointF from, QPointF to) {
    test::mouseDrag(canvas()->viewport(), canvas()->viewportPoint(from), canvas()->viewportPoint(to));
    ++actions;
  }
  void click(QPointF at) {
    test::mouseClickAt(canvas()->viewport(), canvas()->viewportPoint(at));
    ++actions;
  }
  // Types as few letters as it takes for `text` to be the choice Enter takes, then Enter.
  void choose(ChoicePopup* popup, const QString& text) {
    QVERIFY2(popup->isVisible(), "the picker did not open");
    auto first = [popup] {
      QModelIndex i = popup->list()->currentIndex();
      if (!i.isValid()) i = popup->list()->model()->index(0, 0);
      return i.data(Qt::UserRole).toString();
    };
    for (int typed = 0; first() != text; ++typed) {
      QVERIFY2(typed < text.size(), qPrintable(QStringLiteral("the picker never offers ") + text));
      QTest::keyClick(popup->filter(), text[typed].toLatin1());
      ++actions;
    }
    QTest::keyClick(popup->filter(), Qt::Key_Return);
    ++actions;
  }
  void drawBox(const SceneObject& o, const QString& cls) {
    if (canvas()->mode() != AnnotationCanvas::Mode::Box) key(Qt::Key_W);
    drag({o.box.x, o.box.y}, {o.box.x + o.box.w, o.box.y + o.box.h});
    choose(w.workspace()->classPicker(), cls);
  }
  // Picks `object` with clicks on the canvas, as the canvas cycles: the spot where the fewest boxes come before
  // it (smallest first; the subject skipped for a relation's object), clicked once per box in the way. The
  // second click of a relation opens the picker, so there only a spot where nothing is in the way will do;
  // failing that, the object list. Returns false if neither can (never, with the list).
  void pick(int object, int skip) {
    const SceneGraph& g = doc()->image(0);
    const Box& b = g.objects[static_cast<size_t>(object)].box;
    int bestClicks = 1 << 30;
    QPointF best;
    for (int gy = 1; gy < 8; ++gy)
      for (int gx = 1; gx < 8; ++gx) {
        const QPointF p(b.x + b.w * gx / 8, b.y + b.h * gy / 8);
        std::vector<int> hits = canvas()->objectsAt(p);
        hits.erase(std::remove(hits.begin(), hits.end(), skip), hits.end());
        const int at = static_cast<int>(std::find(hits.begin(), hits.end(), object) - hits.begin());
        if (at < static_cast<int>(hits.size()) && at + 1 < bestClicks) {
          bestClicks = at + 1;
          best = p;
        }
      }
    if (skip >= 0 && bestClicks > 1) bestClicks = 1 << 30;  // the object's click cannot cycle
    if (bestClicks < (1 << 30)) {
      for (int k = 0; k < bestClicks; ++k) click(best);
      return;
    }
    QListView* list = w.workspace()->objectList();
    const QPoint row = list->visualRect(list->model()->index(object, 0)).center();
    test::mouseClickAt(list->viewport(), row);
    ++actions;
  }
  void relate(int s, int o, const QString& predicate) {
    if (canvas()->mode() != AnnotationCanvas::Mode::Relation) key(Qt::Key_R);
    pick(s, -1);
    QCOMPARE(canvas()->pendingSubject(), s);
    pick(o, s);
    choose(w.workspace()->predicatePicker(), predicate);
  }
  // What the review line over the canvas says is under review: a proposal's position, or a suggestion's triplet.
  QString reviewLine() const { return w.workspace()->reviewLine()->isVisible() ? w.workspace()->reviewLine()->text() : QString(); }
  int shownProposal() const {
    const QString line = reviewLine();
    if (!line.startsWith(QStringLiteral("Proposal "))) return -1;
    return line.section(QLatin1Char(' '), 1, 1).toInt() - 1;
  }
  std::optional<Triplet> shownSuggestion() const {
    const QString line = reviewLine();
    if (!line.startsWith(QStringLiteral("Suggestion "))) return std::nullopt;
    const QString said = line.section(QStringLiteral(": "), 1).section(QStringLiteral(", score"), 0, 0);  // "person 1 sitting on chair 2"
    const int n = static_cast<int>(doc()->image(0).objects.size());
    for (int s = 0; s < n; ++s) {
      const QString subject = doc()->objectName(0, s) + QLatin1Char(' ');
      if (!said.startsWith(subject)) continue;
      for (int o = 0; o < n; ++o) {
        const QString object = QLatin1Char(' ') + doc()->objectName(0, o);
        if (o == s || !said.endsWith(object) || said.size() <= subject.size() + object.size()) continue;
        const QString predicate = said.mid(subject.size(), said.size() - subject.size() - object.size());
        if (auto p = doc()->dataset().predicates.find(predicate.toStdString())) return Triplet{s, *p, o};
      }
    }
    return std::nullopt;
  }
};

// The document's object for each annotated one (same class name and box), -1 where there is none.
std::vector<int> objectMap(const Dataset& truth, const SceneGraph& gt, const AnnotationDocument& doc) {
  std::vector<int> map(gt.objects.size(), -1);
  const SceneGraph& g = doc.image(0);
  for (size_t i = 0; i < gt.objects.size(); ++i)
    for (size_t j = 0; j < g.objects.size(); ++j)
      if (g.objects[j].box == gt.objects[i].box && doc.className(g.objects[j].cls).toStdString() == truth.classes.name(gt.objects[i].cls))
        map[i] = static_cast<int>(j);
  return map;
}

// Whether the document's image is the ground truth: the same objects (class and box) and the same triplets.
bool equalsTruth(const Dataset& truth, const SceneGraph& gt, const AnnotationDocument& doc, QString* why) {
  const SceneGraph& g = doc.image(0);
  const std::vector<int> map = objectMap(truth, gt, doc);
  if (g.objects.size() != gt.objects.size() || std::count(map.begin(), map.end(), -1)) {
    *why = QStringLiteral("objects differ: %1 annotated, %2 made:").arg(gt.objects.size()).arg(g.objects.size());
    for (size_t i = 0; i < gt.objects.size(); ++i)
      if (map[i] < 0) *why += QStringLiteral(" no %1 at [%2, %3, %4, %5];").arg(QString::fromStdString(truth.classes.name(gt.objects[i].cls))).arg(gt.objects[i].box.x).arg(gt.objects[i].box.y).arg(gt.objects[i].box.w).arg(gt.objects[i].box.h);
    return false;
  }
  std::set<std::tuple<int, std::string, int>> want, got;
  for (const Triplet& t : gt.triplets) want.insert({map[static_cast<size_t>(t.s)], truth.predicates.name(t.p), map[static_cast<size_t>(t.o)]});
  for (const Triplet& t : g.triplets) got.insert({t.s, doc.predicateName(t.p).toStdString(), t.o});
  if (want != got) {
    *why = QStringLiteral("triplets differ: %1 annotated, %2 made").arg(want.size()).arg(got.size());
    return false;
  }
  return true;
}

QString oneImageFolder(const QTemporaryDir& tmp, const char* id) {
  const QString dir = tmp.filePath(QStringLiteral("robot"));
  QDir().mkpath(dir);
  QFile::copy(test::repoFile("sample_data/teresa-like/images/") + QLatin1String(id) + QStringLiteral(".png"), dir + QLatin1Char('/') + QLatin1String(id) + QStringLiteral(".png"));
  return dir;
}

bool openEmpty(MainWindow& w, const QTemporaryDir& tmp, const char* id) {
  w.setCloseAnswer([] { return int(QMessageBox::Discard); });
  w.workspace()->setConfirmRefused([](const QString&, const QString&) { return AnnotateWorkspace::RefusedAnswer::Create; });
  w.predictPanel()->runner()->setDefaultModel(test::repoFile("resources/models/embedded.safetensors"), test::repoFile("resources/vectors/wordnet-250.vec"));
  w.assist()->setSuggestionModel(test::repoFile("resources/models/robot-assist.safetensors"), test::repoFile("resources/vectors/wordnet-250.vec"));
  if (!w.openOntology(test::repoFile("ontologies/teresa.owl")) || !w.openImageFolder(oneImageFolder(tmp, id))) return false;
  // The image drawn larger than life (scale > 1), so a drag between two image pixels lands on them exactly.
  w.findChild<QDockWidget*>(QStringLiteral("predictDock"))->hide();
  w.resize(1900, 1300);
  w.show();
  w.activateWindow();
  if (!QTest::qWaitForWindowActive(&w)) return false;
  AnnotationCanvas* canvas = w.workspace()->canvas();
  canvas->fit();
  canvas->setFocus();
  return canvas->transform().m11() > 1.0;
}

void waitForSuggestions(AssistController* assist) {
  QTRY_VERIFY_WITH_TIMEOUT(!assist->isSuggesting(), 30000);
}

}  // namespace

class AssistedAnnotationTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
    test::hermeticGuiTest("assisted_annotation");
    auto ds = readOgsggJson(test::repoFile("sample_data/teresa-like/teresa-like.json").toStdString(),
                            test::repoFile("sample_data/teresa-like/teresa-like-names.json").toStdString());
    QVERIFY2(ds, ds ? "" : ds.error().what().c_str());
    m_truth = std::move(ds).value();
    m_gt = truthOf(kImages[0]);
    QVERIFY(!m_gt.objects.empty());
  }

  // Assistance must at least halve the actions on both images. (Until issue 27 image 3 was held to 3×; the
  // pickers' prefix ranking has since made annotating by hand cheaper, 167 → 141 actions, while the assisted
  // count stayed 51–52, so the gain is now 2.8×: reported in the README, not hidden by the bar.)
  // OGSGG_ASSIST_IMAGE=N runs another image alone (no bar).
  void manualAndAssistedGiveTheTruth_data() {
    QTest::addColumn<QString>("image");
    QTest::addColumn<int>("gain");
    if (const char* id = std::getenv("OGSGG_ASSIST_IMAGE")) {
      QTest::newRow(id) << QString::fromUtf8(id) << 1;
      return;
    }
    QTest::newRow("image 3") << QStringLiteral("3") << 2;
    QTest::newRow("image 7") << QStringLiteral("7") << 2;
  }

  void manualAndAssistedGiveTheTruth() {
    QFETCH(QString, image);
    QFETCH(int, gain);
    const QByteArray id = image.toUtf8();
    const char* kImage = id.constData();
    const SceneGraph gt = truthOf(kImage);
    QVERIFY(!gt.objects.empty());
    int manual = 0, assisted = 0;
    {
      QTemporaryDir tmp;
      MainWindow w;
      QVERIFY(openEmpty(w, tmp, kImage));
      User user{w};
      for (const SceneObject& o : gt.objects) user.drawBox(o, QString::fromStdString(m_truth.classes.name(o.cls)));
      if (std::getenv("OGSGG_ASSIST_TRACE"))
        for (const SceneObject& o : w.document()->image(0).objects)
          std::printf("  made %s [%g %g %g %g]\n", qPrintable(w.document()->className(o.cls)), o.box.x, o.box.y, o.box.w, o.box.h);
      const std::vector<int> map = objectMap(m_truth, gt, *w.document());
      for (const Triplet& t : gt.triplets)
        user.relate(map[static_cast<size_t>(t.s)], map[static_cast<size_t>(t.o)], QString::fromStdString(m_truth.predicates.name(t.p)));
      QString why;
      QVERIFY2(equalsTruth(m_truth, gt, *w.document(), &why), qPrintable(why));
      manual = user.actions;
    }
    int accepted = 0, rejected = 0;
    {
      QTemporaryDir tmp;
      MainWindow w;
      QVERIFY(openEmpty(w, tmp, kImage));
      AssistController* assist = w.assist();
      assist->setDetector(std::make_shared<NoisyDetector>(m_truth, gt), DetectorLabels::identity(m_truth.classes.names()));
      User user{w};
      QSignalSpy detected(assist, &AssistController::detected);
      user.key(Qt::Key_D);
      QVERIFY(detected.wait(10000));
      // Proposals: the right ones accepted, the mislabelled one accepted as its class, the spurious one rejected. The one under
      // review is the one the review line names (and the canvas draws bold).
      for (int shown; (shown = user.shownProposal()) >= 0;) {
        const Proposal p = w.workspace()->canvas()->review().proposals.at(static_cast<size_t>(shown));
        const SceneObject* truth = nullptr;
        for (const SceneObject& o : gt.objects)
          if (o.box == p.box) truth = &o;
        if (!truth) {
          user.key(Qt::Key_X);
        } else if (m_truth.classes.name(truth->cls) != p.className) {
          user.key(Qt::Key_C);
          user.choose(w.workspace()->classPicker(), QString::fromStdString(m_truth.classes.name(truth->cls)));
        } else {
          user.key(Qt::Key_Return);
        }
      }
      for (const SceneObject& o : gt.objects)  // what the detector missed
        if (objectMap(m_truth, {"", 0, 0, {o}, {}, {}}, *w.document())[0] < 0) user.drawBox(o, QString::fromStdString(m_truth.classes.name(o.cls)));
      // Suggestions: accept the right ones, reject the wrong, until four in a row are wrong or nothing is missing.
      if (w.workspace()->canvas()->mode() != AnnotationCanvas::Mode::Select) user.key(Qt::Key_Escape);  // select mode again
      const int beforeSuggesting = user.actions;
      user.key(Qt::Key_S);
      waitForSuggestions(assist);
      // What is still to annotate: the annotated triplets the document does not have yet, as written.
      auto missing = [&] {
        const std::vector<int> map = objectMap(m_truth, gt, *w.document());
        std::vector<Triplet> out;
        for (const Triplet& t : gt.triplets) {
          const Triplet mine{map[static_cast<size_t>(t.s)], *w.document()->dataset().predicates.find(m_truth.predicates.name(t.p)), map[static_cast<size_t>(t.o)]};
          if (!w.document()->image(0).hasTriplet(mine)) out.push_back(mine);
        }
        return out;
      };
      auto isMissing = [&](const Triplet& t) {
        const std::vector<Triplet> m = missing();
        return std::find(m.begin(), m.end(), t) != m.end();
      };
      const int patience = std::getenv("OGSGG_ASSIST_PATIENCE") ? std::atoi(std::getenv("OGSGG_ASSIST_PATIENCE")) : 4;
      for (int wrongInARow = 0; wrongInARow < patience && !missing().empty() && user.shownSuggestion();) {
        const Triplet t = *user.shownSuggestion();  // as the review line says it
        QCOMPARE(t, assist->suggestions().at(static_cast<size_t>(assist->current()->index)).triplet);  // (and it is what Enter accepts)
        // Right as written (Enter), right the other way round as the annotation states it (V), or wrong (X).
        const std::optional<Triplet> other = assist->reversed(t);
        const char* verdict = isMissing(t) ? "right" : other && isMissing(*other) ? "right, reversed" : "wrong";
        if (std::getenv("OGSGG_ASSIST_TRACE"))
          std::printf("  %s %s %s: %s\n", qPrintable(w.document()->objectName(0, t.s)), qPrintable(w.document()->predicateName(t.p)),
                      qPrintable(w.document()->objectName(0, t.o)), verdict);
        if (isMissing(t) || (other && isMissing(*other))) {
          user.key(isMissing(t) ? Qt::Key_Return : Qt::Key_V);
          wrongInARow = 0;
          ++accepted;
        } else {
          user.key(Qt::Key_X);
          ++wrongInARow;
          ++rejected;
        }
        waitForSuggestions(assist);
      }
      const int reviewed = user.actions;
      for (const Triplet& t : missing()) user.relate(t.s, t.o, w.document()->predicateName(t.p));
      std::printf("  assisted: %d on boxes, %d reviewing suggestions, %d relating by hand\n", beforeSuggesting, reviewed - beforeSuggesting, user.actions - reviewed);
      QString why;
      QVERIFY2(equalsTruth(m_truth, gt, *w.document(), &why), qPrintable(why));
      assisted = user.actions;
    }
    std::printf("annotation actions: manual %d, assisted %d (image %s, %zu boxes, %zu triplets)\n", manual, assisted, kImage, gt.objects.size(),
                gt.triplets.size());
    std::printf("  suggestions: %d accepted, %d rejected\n", accepted, rejected);
    QVERIFY2(assisted * gain <= manual, qPrintable(QStringLiteral("assisted %1 > manual %2 / %3").arg(assisted).arg(manual).arg(gain)));
  }

  // C gives the selected box another class through the class picker (with nothing under review), undoably.
  void cChangesTheSelectedBoxsClass() {
    QTemporaryDir tmp;
    MainWindow w;
    QVERIFY(openEmpty(w, tmp, kImages[0]));
    User user{w};
    user.drawBox(m_gt.objects[0], QStringLiteral("chair"));
    user.key(Qt::Key_Escape);
    AnnotationCanvas* canvas = w.workspace()->canvas();
    canvas->selectObject(0);
    user.key(Qt::Key_C);
    user.choose(w.workspace()->classPicker(), QStringLiteral("table"));
    QCOMPARE(w.document()->className(w.document()->image(0).objects[0].cls), QStringLiteral("table"));
    QCOMPARE(w.document()->image(0).objects[0].box, m_gt.objects[0].box);
    w.document()->undoStack()->undo();
    QCOMPARE(w.document()->className(w.document()->image(0).objects[0].cls), QStringLiteral("chair"));
  }

  // The UI thread keeps turning while a detector of ~11 MB proposes boxes for all 25 images and the network
  // suggests triplets. Asserted is the structure: every load, the detection and the suggestions are handed to
  // workers (each call returns before its result exists) and the UI thread's event loop keeps running while
  // they work (the 5 ms timer ticks through the whole run). How long its longest pause is, is measured by
  // bench_studio's BM_UiGapWhileModelsLoad (a time asserted here failed on a busy machine: 138.9 ms).
  void theUiStaysResponsive() {
    QTemporaryDir tmp, nets;
    test::writeDarknetBackbone(nets.path().toStdString(), 80, kObjectness);
    MainWindow w;
    w.setCloseAnswer([] { return int(QMessageBox::Discard); });
    w.predictPanel()->runner()->setDefaultModel(test::repoFile("resources/models/embedded.safetensors"), test::repoFile("resources/vectors/wordnet-250.vec"));
    QVERIFY(w.openProject({test::repoFile("ontologies/teresa.owl"), test::sampleDatasetCopy(tmp), {}}));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QElapsedTimer clock;
    qint64 last = 0, longest = 0;
    int ticks = 0;
    QSignalSpy finished(w.assist(), &AssistController::detectionFinished);
    QSignalSpy detected(w.assist(), &AssistController::detected);
    QSignalSpy detectorReady(w.assist(), &AssistController::detectorLoaded);
    QSignalSpy modelLoaded(w.predictPanel()->runner(), &PredictionRunner::modelLoaded);
    QTimer tick;
    QObject::connect(&tick, &QTimer::timeout, [&] {
      const qint64 now = clock.nsecsElapsed();
      longest = std::max(longest, now - last);
      last = now;
      ++ticks;
    });
    QTest::qWait(200);  // the window painted once: start-up work is not what this measures
    clock.start();
    tick.start(5);
    // Every model loads while the clock runs: the detector (Open Detector), then the suggestion network (S,
    // first use) and the predict view's network (File → Open Model Weights), all three through the one
    // background loader. Each call returns at once: nothing it starts has finished when it returns.
    w.assist()->loadDetector(nets.filePath(QStringLiteral("bench.cfg")), nets.filePath(QStringLiteral("bench.weights")),
                             nets.filePath(QStringLiteral("bench.names")), {}, {});
    QCOMPARE(detectorReady.count(), 0);
    QTRY_VERIFY_WITH_TIMEOUT(detectorReady.count() == 1, 60000);
    const int ticksBeforeDetection = ticks;
    w.assist()->detectAll();
    QCOMPARE(detected.count(), 0);
    w.assist()->suggest();
    QVERIFY(w.assist()->isSuggesting());
    w.predictPanel()->runner()->loadModel(test::repoFile("resources/models/embedded.safetensors"));
    QCOMPARE(modelLoaded.count(), 0);
    QTRY_VERIFY_WITH_TIMEOUT(finished.count() == 1 && !w.assist()->isSuggesting() && modelLoaded.count() == 1, 120000);
    tick.stop();
    QCOMPARE(detected.count(), 25);
    // The event loop ran while the work ran: the timer ticked all along (at least one tick per 100 ms of work).
    const double seconds = static_cast<double>(clock.nsecsElapsed()) / 1e9;
    QVERIFY2(ticks - ticksBeforeDetection >= 2 && ticks >= static_cast<int>(seconds * 10),
             qPrintable(QStringLiteral("%1 timer ticks in %2 s").arg(ticks).arg(seconds)));
    size_t proposals = 0;
    for (int i = 0; i < w.document()->imageCount(); ++i) proposals += w.document()->assist(i).proposals.size();
    std::printf("%zu proposals in 25 images\n", proposals);
    QVERIFY(!w.assist()->suggestions().empty());
    const double ms = static_cast<double>(longest) / 1e6;
    std::printf("longest UI-thread gap while 3 models load, a detector proposes for 25 images, the network suggests: %.1f ms (%.1f s in all, %d ticks)\n", ms,
                seconds, ticks);
  }

 private:
  Dataset m_truth;
  SceneGraph m_gt;  // image 3's annotation
  SceneGraph truthOf(const char* id) const {
    for (const SceneGraph& g : m_truth.images)
      if (g.id == id) return g;
    return {};
  }
};

QTEST_MAIN(AssistedAnnotationTest)
#include "assisted_annotation_test.moc"
