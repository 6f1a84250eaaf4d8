// The Review panel as a user meets it: a noisy copy of the sample set reviewed with the embedded model off the UI
// thread; a finding chosen shows its image with its objects highlighted; A applies its fix as one undo step (and the
// finding is back after an undo), X dismisses it and it stays away on a refresh and when the dataset is opened again;
// the image list sorts by "annotate next".

#include <QAction>
#include <QFileInfo>
#include <QListView>
#include <QMessageBox>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "core/curate/annotation_noise.h"
#include "core/curate/dismissed_findings.h"
#include "core/scene/formats/ogsgg_json.h"
#include "tests/widgets/gui_test_support.h"
#include "widgets/annotate/annotate_workspace.h"
#include "widgets/annotate/annotation_canvas.h"
#include "widgets/annotate/annotation_document.h"
#include "widgets/predict/predict_panel.h"
#include "widgets/predict/prediction_runner.h"
#include "widgets/review/review_panel.h"
#include "widgets/review/review_runner.h"
#include "widgets/shell/main_window.h"

using namespace ogsgg;

namespace {
QString repo(const char* relative) { return test::repoFile(relative); }
}  // namespace

class ReviewTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::hermeticGuiTest("review"); }

  void reviewAppliesDismissesAndRanks() {
    QTemporaryDir tmp;
    const QString path = test::sampleDatasetCopy(tmp);
    // The sample with known errors (wrong predicates, duplicate boxes), and its last five images not yet annotated.
    auto ds = readOgsggJson(path.toStdString(), defaultNamesPath(path.toStdString()));
    QVERIFY(ds);
    auto onto = Ontology::load(repo("ontologies/teresa.owl").toStdString());
    QVERIFY(onto);
    const NoiseManifest manifest = injectNoise(*ds, *onto, {0.15, 0, 0, 0.04}, 5);
    QVERIFY(manifest.count(InjectedError::Kind::DuplicateBox) > 0);
    QStringList stripped;
    for (size_t i = ds->images.size() - 5; i < ds->images.size(); ++i) {
      ds->images[i].triplets.clear();
      stripped << QString::fromStdString(ds->images[i].id);
    }
    QVERIFY(writeOgsggJson(*ds, path.toStdString(), defaultNamesPath(path.toStdString())));

    MainWindow w;
    w.setCloseAnswer([] { return int(QMessageBox::Discard); });
    w.predictPanel()->runner()->setDefaultModel(repo("resources/models/embedded.safetensors"), repo("resources/vectors/wordnet-250.vec"));
    QVERIFY(w.openProject({repo("ontologies/teresa.owl"), path, {}}));
    w.show();
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    ReviewPanel* panel = w.reviewPanel();
    panel->setRefreshDelay(1);  // re-review right after an edit
    QSignalSpy done(panel->runner(), &ReviewRunner::finished);
    QSignalSpy failed(panel->runner(), &ReviewRunner::failed);
    QSignalSpy started(panel->runner(), &ReviewRunner::started);
    // Ctrl+Shift+R, the menu's key, runs it.
    QTest::keyClick(w.workspace()->canvas(), Qt::Key_R, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY2(started.count() == 1, "Ctrl+Shift+R did not start the review");
    QVERIFY2(done.wait(60000), failed.isEmpty() ? "no result" : qPrintable(failed.first().first().toString()));
    QVERIFY(panel->runner()->modelName().contains(QStringLiteral("embedded")));
    std::vector<const Finding*> shown = panel->shown();
    QVERIFY(shown.size() > 20);
    size_t duplicates = 0;
    for (const Finding* f : shown) duplicates += f->kind == FindingKind::DuplicateBox;
    QCOMPARE(duplicates, manifest.count(InjectedError::Kind::DuplicateBox));  // a box twice is always found

    // The first wrong-predicate finding: chosen, its image is shown with its two objects highlighted.
    int row = -1;
    for (size_t r = 0; r < shown.size() && row < 0; ++r)
      if (shown[r]->kind == FindingKind::WrongPredicate) row = static_cast<int>(r);
    QVERIFY(row >= 0);
    const Finding wrong = *shown[static_cast<size_t>(row)];
    panel->table()->setFocus();
    panel->table()->selectRow(row);
    QCOMPARE(w.workspace()->currentImage(), static_cast<int>(wrong.image));
    QCOMPARE(w.workspace()->canvas()->highlighted(), (std::set<int>(wrong.objects.begin(), wrong.objects.end())));
    // A: the predicate the model prefers, one undo step.
    const int image = static_cast<int>(wrong.image);
    const SceneGraph before = w.document()->image(image);
    const int steps = w.document()->undoStack()->count();
    QTest::keyClick(panel->table(), Qt::Key_A);
    QCOMPARE(w.document()->undoStack()->count(), steps + 1);
    const SceneGraph& after = w.document()->image(image);
    const std::string fixedName = panel->runner()->reviewed().predicates.name(wrong.fix.triplet.p);
    bool fixed = false, old = false;
    for (const Triplet& t : after.triplets) {
      fixed = fixed || (t.s == wrong.fix.triplet.s && t.o == wrong.fix.triplet.o && w.document()->predicateName(t.p).toStdString() == fixedName);
      old = old || (t.s == wrong.triplet->s && t.o == wrong.triplet->o &&
                    w.document()->predicateName(t.p).toStdString() == panel->runner()->reviewed().predicates.name(wrong.triplet->p));
    }
    QVERIFY(fixed);
    QVERIFY(!old);
    QCOMPARE(after.objects.size(), before.objects.size());  // A did not also accept a proposal or anything else
    // The edit starts a new review (here at once); undo brings the triplet back.
    QVERIFY(done.wait(60000));
    w.document()->undoStack()->undo();
    QCOMPARE(w.document()->image(image), before);
    QVERIFY(done.wait(60000));
    // The review after the undo finds the wrong predicate again: an applied fix hides its finding only until then.
    const std::string wrongKey = DismissedFindings::key(wrong, panel->runner()->reviewed());
    auto isWrong = [&](const Finding* f) { return DismissedFindings::key(*f, panel->runner()->reviewed()) == wrongKey; };
    shown = panel->shown();
    QVERIFY(std::any_of(shown.begin(), shown.end(), isWrong));

    // X dismisses the current finding; it stays away on a refresh of the same annotation.
    shown = panel->shown();
    const size_t count = shown.size();
    panel->table()->setFocus();
    panel->table()->selectRow(0);
    const std::string dismissedKey = DismissedFindings::key(*shown[0], panel->runner()->reviewed());
    auto isDismissed = [&](const Finding* f) { return DismissedFindings::key(*f, panel->runner()->reviewed()) == dismissedKey; };
    QTest::keyClick(panel->table(), Qt::Key_X);
    shown = panel->shown();
    QCOMPARE(shown.size(), count - 1);
    QVERIFY(std::none_of(shown.begin(), shown.end(), isDismissed));
    panel->refresh();
    QVERIFY(done.wait(60000));
    QCOMPARE(panel->shown().size(), count - 1);
    // It is kept beside the dataset, and stays dismissed when the dataset is opened again and reviewed anew.
    const QString kept = QString::fromStdString(DismissedFindings::besideDataset(path.toStdString()));
    QVERIFY(QFileInfo::exists(kept));
    w.setRecoveryAnswer([](const QString&) { return false; });
    QVERIFY(w.openProject({repo("ontologies/teresa.owl"), path, {}}));
    QVERIFY(panel->shown().empty());  // nothing until the review runs on the reopened dataset
    panel->refresh();
    QVERIFY(done.wait(60000));
    shown = panel->shown();
    QCOMPARE(shown.size(), count - 1);
    QVERIFY(std::none_of(shown.begin(), shown.end(), isDismissed));
    // The command line reads the same file: `ogsgg review --dismissed` (tests/cli/review_cli_test.cpp).
    auto file = DismissedFindings::read(kept.toStdString());
    QVERIFY(file && file->size() == 1);

    // Filters: one kind; this image only.
    panel->setKindFilter(static_cast<int>(FindingKind::DuplicateBox));
    QCOMPARE(panel->shown().size(), duplicates);
    panel->setKindFilter(-1);

    // View → Sort Images by Annotate Next: the five images without triplets come first in the list.
    QAction* sort = nullptr;
    for (QAction* a : w.findChildren<QAction*>())
      if (a->text().contains(QStringLiteral("Annotate Next"))) sort = a;
    QVERIFY(sort);
    sort->trigger();
    QVERIFY(done.wait(60000));
    QCOMPARE(panel->runner()->annotateNext().size(), size_t(5));
    QAbstractItemModel* list = w.workspace()->imageList()->model();
    QStringList firstFive;
    for (int r = 0; r < 5; ++r) firstFive << list->index(r, 0).data().toString().section(QLatin1Char(' '), 0, 0);
    std::sort(firstFive.begin(), firstFive.end());
    std::sort(stripped.begin(), stripped.end());
    QCOMPARE(firstFive, stripped);
    // Page Down follows the list's order.
    const QString first = list->index(0, 0).data().toString().section(QLatin1Char(' '), 0, 0);
    const QString second = list->index(1, 0).data().toString().section(QLatin1Char(' '), 0, 0);
    w.workspace()->setImage(w.document()->imageCount() - 1);
    int at = -1;
    for (int i = 0; i < w.document()->imageCount(); ++i)
      if (QString::fromStdString(w.document()->image(i).id) == first) at = i;
    w.workspace()->setImage(at);
    w.workspace()->nextImage();
    QCOMPARE(QString::fromStdString(w.document()->image(w.workspace()->currentImage()).id), second);
    sort->trigger();  // off: the dataset's order again
    QCOMPARE(list->index(0, 0).data().toString().section(QLatin1Char(' '), 0, 0), QString::fromStdString(w.document()->image(0).id));
  }
};

QTEST_MAIN(ReviewTest)
#include "review_test.moc"
