// Model assistance in the document: proposals are not annotations until accepted; accepting, rejecting,
// accepting all above a threshold and accepting suggestions are each one undo step; a rejected suggestion
// follows its objects when an earlier object is deleted.

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "core/ontology/ontology.h"
#include "core/scene/formats/dataset_format.h"
#include "core/scene/formats/ogsgg_json.h"
#include "tests/widgets/gui_test_support.h"
#include "widgets/annotate/annotation_document.h"
#include "widgets/annotate/annotation_models.h"

using namespace ogsgg;

class AssistDocumentTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::hermeticGuiTest("assist_document"); }

  // Nudges of one box merge into one undo step on any image of a big dataset (the merge key was image·65536 +
  // object, an int that overflowed past image 32,767: issue 28).
  void boxMovesMergeOnImagesPast32767() {
    QTemporaryDir tmp;
    Dataset big;
    big.classes.add("chair");
    for (int i = 0; i < 40000; ++i) big.images.push_back({std::to_string(i + 1), 64, 64, {}, {}, {}});
    big.images[32769].objects = {{0, {1, 1, 10, 10}}, {0, {30, 30, 10, 10}}};
    big.images[1].objects = {{0, {1, 1, 10, 10}}};
    const QString path = tmp.filePath(QStringLiteral("big.json"));
    QVERIFY(writeOgsggJson(big, path.toStdString(), tmp.filePath(QStringLiteral("big-names.json")).toStdString()));
    AnnotationDocument doc;
    QVERIFY(doc.open(path, tmp.path(), nullptr));
    doc.setBox(32769, 0, {2, 1, 10, 10}, true);
    doc.setBox(32769, 0, {3, 1, 10, 10}, true);
    QCOMPARE(doc.undoStack()->count(), 1);  // one step
    doc.setBox(32769, 1, {31, 30, 10, 10}, true);
    doc.setBox(1, 0, {2, 1, 10, 10}, true);  // another object, another image: steps of their own
    QCOMPARE(doc.undoStack()->count(), 3);
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QCOMPARE(doc.image(32769).objects[0].box, (Box{1, 1, 10, 10}));
  }

  // Live validation follows the studio's semantics: a person sitting on two chairs breaks person ⊑ ≤ 1 sitting on
  // (restrictions), and nothing under the paper's axioms; an edit that adds the second chair is reported at once.
  void validationFollowsTheSemantics() {
    QTemporaryDir tmp;
    Dataset ds;
    for (const char* c : {"person", "chair"}) ds.classes.add(c);
    ds.predicates.add("sitting on");
    ds.images.push_back({"1", 64, 64, {{0, {1, 1, 10, 20}}, {1, {20, 1, 10, 10}}, {1, {40, 1, 10, 10}}}, {{0, 0, 1}}, {}});
    const QString path = tmp.filePath(QStringLiteral("k.json"));
    QVERIFY(writeOgsggJson(ds, path.toStdString(), tmp.filePath(QStringLiteral("k-names.json")).toStdString()));
    auto onto = Ontology::load(test::repoFile("tests/data/ontology/kitchen-restrictions.ttl").toStdString());
    QVERIFY(onto);
    AnnotationDocument doc;
    QVERIFY(doc.open(path, tmp.path(), nullptr));
    doc.setOntology(std::make_shared<const Ontology>(std::move(onto).value()));
    QVERIFY(doc.violations(0).empty());
    QVERIFY(doc.addTriplet(0, 0, QStringLiteral("sitting on"), 2));
    QCOMPARE(doc.violations(0).size(), size_t(1));
    QCOMPARE(doc.violations(0)[0].kind, Violation::Kind::AtMostOne);
    QVERIFY(QString::fromStdString(doc.violations(0)[0].explanation).contains(QStringLiteral("person 1 has 2 (chair 1, chair 2)")));
    doc.setSemantics(Semantics::Paper);
    QVERIFY(doc.violations(0).empty());
    doc.setSemantics(Semantics::Restrictions);
    QCOMPARE(doc.violations(0).size(), size_t(1));
  }

  // A dataset opened from SGG-Benchmark COCO is saved as COCO (not replaced by og-sgg JSON); one opened from a
  // format Save does not write over (a Label Studio export, whose other annotators Save would drop) is not saved
  // over, and Export Dataset As writes any writable format.
  void saveKeepsTheFormatOrRefuses() {
    QTemporaryDir tmp;
    const QString coco = tmp.filePath(QStringLiteral("set.json"));
    QVERIFY(QFile::copy(test::repoFile("tests/data/scenes/kitchen-coco.json"), coco));
    AnnotationDocument doc;
    QVERIFY(doc.open(coco, tmp.path(), nullptr));
    QCOMPARE(doc.saveFormat(), std::string("sgg-coco"));
    doc.setBox(0, 0, {12, 20, 100, 300}, false);
    QString error;
    QVERIFY2(doc.save(&error), qPrintable(error));
    QCOMPARE(datasetFormatFor(coco.toStdString())->name(), std::string("sgg-coco"));
    auto back = readDataset(coco.toStdString());
    QVERIFY(back);
    QCOMPARE(back->images[0].objects[0].box, (Box{12, 20, 100, 300}));

    const QString ls = tmp.filePath(QStringLiteral("export.json"));
    QVERIFY(QFile::copy(test::repoFile("tests/data/scenes/kitchen-label-studio.json"), ls));
    AnnotationDocument lead;
    QVERIFY(!lead.open(ls, tmp.path(), &error));  // two annotators: whose?
    QVERIFY(error.contains(QStringLiteral("--annotator")));
    QVERIFY2(lead.open(ls, tmp.path(), &error, false, QStringLiteral("lead@example.org")), qPrintable(error));
    QCOMPARE(lead.imageCount(), 1);
    QVERIFY(lead.saveFormat().empty());
    QVERIFY(!lead.save(&error));
    QVERIFY(error.contains(QStringLiteral("Save As")));
    const QString psg = tmp.filePath(QStringLiteral("psg.json"));
    QVERIFY2(lead.exportDataset(psg, "psg", &error), qPrintable(error));
    QCOMPARE(datasetFormatFor(psg.toStdString())->name(), std::string("psg"));
    QCOMPARE(lead.datasetPath(), ls);  // the document keeps its own file
    // Exported for Label Studio with an ontology, its labelling config offers every class and predicate of it
    // (teresa.owl: 18 and 8), while the document's vocabulary stays as it was.
    auto onto = Ontology::load(test::repoFile("ontologies/teresa.owl").toStdString());
    QVERIFY(onto);
    lead.setOntology(std::make_shared<const Ontology>(std::move(onto).value()));
    const int classesBefore = lead.dataset().classes.size();
    const QString again = tmp.filePath(QStringLiteral("again.json"));
    QVERIFY2(lead.exportDataset(again, "label-studio", &error), qPrintable(error));
    QFile config(tmp.filePath(QStringLiteral("again-config.xml")));
    QVERIFY(config.open(QIODevice::ReadOnly));
    const QString xml = QString::fromUtf8(config.readAll());
    QCOMPARE(xml.count(QStringLiteral("<Label value=")), 18);
    QCOMPARE(xml.count(QStringLiteral("<Relation value=")), 8);
    QCOMPARE(lead.dataset().classes.size(), classesBefore);
  }

  void proposalsAcceptRejectUndo() {
    QTemporaryDir tmp;
    AnnotationDocument doc;
    QVERIFY(doc.open(test::sampleDatasetCopy(tmp), tmp.filePath(QStringLiteral("teresa-like/images")), nullptr));
    const SceneGraph before = doc.image(0);
    const int classes = doc.dataset().classes.size();
    doc.setProposals(0, {{"person", "person", 0.9f, {10, 10, 50, 100}}, {"", "dog", 0.6f, {100, 100, 30, 30}}, {"chair", "chair", 0.3f, {5, 5, 20, 20}}});
    QCOMPARE(doc.image(0), before);  // not annotations
    QCOMPARE(doc.assist(0).proposals.size(), size_t(3));
    ImageListModel list(&doc);
    QVERIFY(list.index(0).data().toString().endsWith(QStringLiteral(", 3 proposals")));  // the image list says what waits
    const int object = doc.acceptProposal(0, 0);
    QCOMPARE(object, static_cast<int>(before.objects.size()));
    QCOMPARE(doc.className(doc.image(0).objects.back().cls), QStringLiteral("person"));
    QCOMPARE(doc.image(0).objects.back().box, (Box{10, 10, 50, 100}));
    QCOMPARE(doc.assist(0).proposals.size(), size_t(2));
    // An unmapped class is relabelled as it is accepted.
    doc.acceptProposal(0, 0, QStringLiteral("plant"));
    QCOMPARE(doc.className(doc.image(0).objects.back().cls), QStringLiteral("plant"));
    doc.rejectProposal(0, 0);
    QVERIFY(doc.assist(0).proposals.empty());
    QCOMPARE(doc.image(0).objects.size(), before.objects.size() + 2);
    // Undo: the rejected proposal returns; then the relabelled one; then the first; then they were never proposed.
    doc.undoStack()->undo();
    QCOMPARE(doc.assist(0).proposals.size(), size_t(1));
    doc.undoStack()->undo();
    QCOMPARE(doc.assist(0).proposals.size(), size_t(2));
    QCOMPARE(doc.image(0).objects.size(), before.objects.size() + 1);
    doc.undoStack()->undo();
    doc.undoStack()->undo();
    QCOMPARE(doc.image(0), before);
    QVERIFY(doc.assist(0).proposals.empty());
    QCOMPARE(doc.dataset().classes.size(), classes);
    doc.undoStack()->redo();
    QCOMPARE(doc.assist(0).proposals.size(), size_t(3));
    // Accept every proposal at or above 0.5 in one step.
    QCOMPARE(doc.acceptProposalsAbove(0, 0.5f), 2);
    QCOMPARE(doc.assist(0).proposals.size(), size_t(1));
    QCOMPARE(doc.className(doc.image(0).objects.back().cls), QStringLiteral("dog"));  // under the detector's label
    doc.undoStack()->undo();
    QCOMPARE(doc.image(0), before);
  }

  void suggestionsAcceptRejectUndo() {
    QTemporaryDir tmp;
    AnnotationDocument doc;
    QVERIFY(doc.open(test::sampleDatasetCopy(tmp), tmp.filePath(QStringLiteral("teresa-like/images")), nullptr));
    SceneGraph g = doc.image(1);
    QVERIFY(g.objects.size() >= 4);
    const int nextTo = *doc.dataset().predicates.find("next to");
    std::vector<Triplet> fresh;
    for (int s = 0; s < 4 && fresh.size() < 2; ++s)
      for (int o = 0; o < 4 && fresh.size() < 2; ++o)
        if (s != o && !g.hasTriplet({s, nextTo, o})) fresh.push_back({s, nextTo, o});
    QCOMPARE(doc.acceptSuggestions(1, fresh), 2);
    QVERIFY(doc.image(1).hasTriplet(fresh[0]) && doc.image(1).hasTriplet(fresh[1]));
    QCOMPARE(doc.acceptSuggestions(1, fresh), 0);  // nothing new: no step
    doc.undoStack()->undo();
    QCOMPARE(doc.image(1), g);
    // Rejected suggestions are remembered with their objects: deleting object 0 shifts them.
    const Triplet rejected{2, nextTo, 3};
    doc.rejectSuggestion(1, rejected);
    QVERIFY(doc.assist(1).rejected.count(rejected));
    doc.removeObject(1, 0);
    QVERIFY(doc.assist(1).rejected.count(Triplet{1, nextTo, 2}));
    doc.undoStack()->undo();
    QVERIFY(doc.assist(1).rejected.count(rejected));
    doc.undoStack()->undo();
    QVERIFY(doc.assist(1).rejected.empty());
  }
};

QTEST_MAIN(AssistDocumentTest)
#include "assist_document_test.moc"
