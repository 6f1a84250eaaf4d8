// Compare With… as a lead uses it: a second annotation of the sample set with three known differences on the first
// image (a box only they drew, a triplet only I wrote, a pair whose predicates differ); each settled with its key
// (T, N, M) as one undo step, undone and redone; the image list shows the agreement; the settled dataset is saved
// with the lead's name and the time in each image they settled; "neither" leaves nothing behind to settle.

#include <QAbstractItemModel>
#include <QListView>
#include <QListWidget>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include "core/scene/formats/ogsgg_json.h"
#include "tests/widgets/gui_test_support.h"
#include "widgets/annotate/annotate_workspace.h"
#include "widgets/annotate/annotation_canvas.h"
#include "widgets/annotate/annotation_document.h"
#include "widgets/compare/compare_panel.h"
#include "widgets/shell/main_window.h"

using namespace ogsgg;

class CompareTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::hermeticGuiTest("compare"); }

  void settlesThreeDifferencesWithKeys() {
    QTemporaryDir tmp;
    const QString path = test::sampleDatasetCopy(tmp);
    auto mine = readOgsggJson(path.toStdString(), defaultNamesPath(path.toStdString()));
    QVERIFY(mine);
    // Two triplets of image 1 on pairs nothing else of it relates (either way).
    const SceneGraph& first = mine->images[0];
    auto alone = [&](const Triplet& t) {
      return std::count_if(first.triplets.begin(), first.triplets.end(), [&](const Triplet& u) {
               return (u.s == t.s && u.o == t.o) || (u.s == t.o && u.o == t.s);
             }) == 1;
    };
    std::vector<size_t> picked;
    for (size_t k = 0; k < first.triplets.size() && picked.size() < 2; ++k)
      if (alone(first.triplets[k]) && (picked.empty() || (first.triplets[picked[0]].s != first.triplets[k].s && first.triplets[picked[0]].o != first.triplets[k].o)))
        picked.push_back(k);
    QCOMPARE(picked.size(), size_t(2));
    const Triplet dropped = first.triplets[picked[0]], changed = first.triplets[picked[1]];
    const int nextTo = *mine->predicates.find("next to"), holding = *mine->predicates.find("holding");
    const int otherPredicate = changed.p == nextTo ? holding : nextTo;
    Dataset theirs = *mine;
    SceneGraph& their = theirs.images[0];
    their.triplets.erase(std::find(their.triplets.begin(), their.triplets.end(), dropped));
    std::find(their.triplets.begin(), their.triplets.end(), changed)->p = otherPredicate;
    their.objects.push_back({*theirs.classes.find("cup"), {600, 2, 30, 20}, std::nullopt});
    const QString theirPath = tmp.filePath(QStringLiteral("theirs.json"));
    QVERIFY(writeOgsggJson(theirs, theirPath.toStdString(), defaultNamesPath(theirPath.toStdString())));

    MainWindow w;
    w.setCloseAnswer([] { return int(QMessageBox::Discard); });
    w.setAnnotator(QStringLiteral("Lead Annotator"));
    QVERIFY(w.openProject({test::repoFile("ontologies/teresa.owl"), path, {}}));
    w.show();
    w.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&w));
    w.workspace()->setImage(0);
    QVERIFY(w.compareWith(theirPath));
    ComparePanel* panel = w.comparePanel();
    QVERIFY(panel->comparing());
    auto kinds = [&] {
      std::multiset<ImageDifference::Kind> k;
      for (const ImageDifference& d : panel->shown()) k.insert(d.kind);
      return k;
    };
    QCOMPARE(kinds(), (std::multiset<ImageDifference::Kind>{ImageDifference::Kind::BoxOnlyTheirs, ImageDifference::Kind::TripletsOnlyMine,
                                                             ImageDifference::Kind::PredicatesDiffer}));
    // The canvas draws their box and their triplet.
    QCOMPARE(w.workspace()->canvas()->comparison().image, 0);
    QCOMPARE(w.workspace()->canvas()->comparison().theirs.size(), size_t(1));
    QCOMPARE(w.workspace()->canvas()->comparison().edges.size(), size_t(1));
    // The image list says how far they agree (the other images: fully).
    QAbstractItemModel* list = w.workspace()->imageList()->model();
    QVERIFY(list->index(0, 0).data().toString().contains(QStringLiteral("agreement 0.")));
    QVERIFY(list->index(1, 0).data().toString().contains(QStringLiteral("agreement 1.00")));

    auto settle = [&](ImageDifference::Kind kind, Qt::Key key) {
      int row = -1;
      for (size_t r = 0; r < panel->shown().size(); ++r)
        if (panel->shown()[r].kind == kind) row = static_cast<int>(r);
      QVERIFY(row >= 0);
      panel->list()->setFocus();
      panel->list()->setCurrentRow(row);
      const int steps = w.document()->undoStack()->index();
      QTest::keyClick(panel->list(), key);
      QCOMPARE(w.document()->undoStack()->index(), steps + 1);
    };
    const size_t objects = w.document()->image(0).objects.size();
    settle(ImageDifference::Kind::BoxOnlyTheirs, Qt::Key_T);  // theirs: their cup is added
    QCOMPARE(w.document()->image(0).objects.size(), objects + 1);
    QCOMPARE(w.document()->className(w.document()->image(0).objects.back().cls), QStringLiteral("cup"));
    settle(ImageDifference::Kind::PredicatesDiffer, Qt::Key_M);  // mine: nothing changes, it is settled
    QVERIFY(w.document()->image(0).hasTriplet(changed));
    settle(ImageDifference::Kind::TripletsOnlyMine, Qt::Key_N);  // neither: my triplet goes
    QVERIFY(!w.document()->image(0).hasTriplet(dropped));
    QVERIFY(panel->shown().empty());
    QVERIFY(list->index(0, 0).data().toString().contains(QStringLiteral("agreement")));
    // Undo brings the last one back, triplet and difference; redo settles it again.
    w.document()->undoStack()->undo();
    QVERIFY(w.document()->image(0).hasTriplet(dropped));
    QCOMPARE(panel->shown().size(), size_t(1));
    w.document()->undoStack()->redo();
    QVERIFY(panel->shown().empty());

    // Saved: the settled annotation, with who settled it and when.
    QVERIFY(w.save());
    auto saved = readOgsggJson(path.toStdString(), defaultNamesPath(path.toStdString()));
    QVERIFY(saved);
    const SceneGraph& s = saved->images[0];
    QCOMPARE(s.objects.size(), objects + 1);
    QCOMPARE(saved->classes.name(s.objects.back().cls), std::string("cup"));
    QVERIFY(!s.hasTriplet(dropped));
    QVERIFY(s.hasTriplet(changed));
    QCOMPARE(s.provenance.annotator, std::string("Lead Annotator"));
    QVERIFY(s.provenance.time.size() >= 19);  // 2026-12-20T07:00:00Z
    QVERIFY(saved->images[1].provenance.empty());  // not edited

    // Neither, on the pair whose predicates differ, takes neither side and leaves nothing to settle behind (their
    // triplet does not come back as "only theirs").
    for (int k = 0; k < 3; ++k) w.document()->undoStack()->undo();
    QCOMPARE(panel->shown().size(), size_t(3));
    settle(ImageDifference::Kind::PredicatesDiffer, Qt::Key_N);
    QCOMPARE(panel->shown().size(), size_t(2));
    QVERIFY(!w.document()->image(0).hasTriplet(changed));
    QVERIFY(!w.document()->image(0).hasTriplet({changed.s, otherPredicate, changed.o}));
  }
};

QTEST_MAIN(CompareTest)
#include "compare_test.moc"
