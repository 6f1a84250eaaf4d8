// The studio's predict view, offscreen: run the embedded model on a sample image (off the UI thread),
// both graphs filled, the OG-SGG graph obeying C (constraints) and the axioms (axioms), K / k / level
// updating graphs and metrics, the dataset evaluation equal to `ogsgg evaluate`, the Turtle export
// loading back through our RdfGraph with every individual typed by its class.

#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <tuple>

#include <QDialogButtonBox>
#include <QDir>
#include <QFile>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QMessageBox>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include "core/ontology/constraint_tensor.h"
#include <QPlainTextEdit>
#include <QTableWidget>
#include "core/ontology/rdf_graph.h"
#include "core/ontology/scene_binding.h"
#include "core/scene/formats/ogsgg_json.h"
#include "widgets/annotate/annotate_workspace.h"
#include "widgets/annotate/annotation_document.h"
#include "widgets/predict/comparison_view.h"
#include "widgets/predict/dataset_evaluation_view.h"
#include "widgets/predict/import_predictions_dialog.h"
#include "widgets/predict/predict_panel.h"
#include "widgets/predict/prediction_runner.h"
#include "widgets/predict/scene_graph_view.h"
#include "tests/widgets/gui_test_support.h"
#include "widgets/shell/main_window.h"

using namespace ogsgg;

namespace {

QString repo(const char* relative) { return QStringLiteral(OGSGG_SOURCE_DIR "/") + QString::fromUtf8(relative); }

void predictAndWait(PredictPanel* panel) {
  QSignalSpy done(panel, &PredictPanel::predicted);
  panel->predict();
  QVERIFY(done.wait(30000));
}

}  // namespace

// tests/data/scenes/kitchen-sgb's test set (person 1 sitting on chair 1) copied into `tmp` and opened, image 0 shown.
bool openKitchenSgb(MainWindow& w, const QTemporaryDir& tmp) {
  const QString path = tmp.filePath(QStringLiteral("test.json"));
  if (!QFile::copy(repo("tests/data/scenes/kitchen-sgb/test.json"), path) ||
      !QFile::copy(repo("tests/data/scenes/kitchen-sgb/test-names.json"), tmp.filePath(QStringLiteral("test-names.json"))))
    return false;
  w.setCloseAnswer([] { return int(QMessageBox::Discard); });
  if (!w.openProject({repo("ontologies/teresa.owl"), path, {}})) return false;
  w.workspace()->setImage(0);
  return true;
}

class PredictTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::hermeticGuiTest("predict"); }

  void predictCompareExport() {
    MainWindow w;
    w.setCloseAnswer([] { return int(QMessageBox::Discard); });
    w.predictPanel()->runner()->setDefaultModel(repo("resources/models/embedded.safetensors"), repo("resources/vectors/wordnet-250.vec"));
    QTemporaryDir sample;
    QVERIFY(w.openProject({repo("ontologies/teresa.owl"), test::sampleDatasetCopy(sample), {}}));
    w.workspace()->setImage(3);
    PredictPanel* panel = w.predictPanel();
    predictAndWait(panel);
    QVERIFY(panel->comparison().has_value());
    QVERIFY(!panel->view()->baselineView()->graph().edges.empty());
    QVERIFY(!panel->view()->ogsggView()->graph().edges.empty());
    QVERIFY(panel->view()->prunedList()->count() > 0);

    const Ontology& onto = *w.document()->ontology();
    const Dataset& ds = w.document()->dataset();
    const SceneGraph& g = w.document()->image(3);
    const SceneBinding binding = SceneBinding::bind(onto, ds.classes, ds.predicates);
    std::vector<int> every(onto.classes().size());
    std::iota(every.begin(), every.end(), 0);
    const ConstraintTensor C = ConstraintTensor::build(onto, every);  // axis i = class i, column p = property p
    auto allowed = [&](const RankedTriplet& t) {
      const int cs = binding.ontologyClass(g.objects[static_cast<size_t>(t.s)].cls), co = binding.ontologyClass(g.objects[static_cast<size_t>(t.o)].cls);
      const int p = binding.ontologyProperty(t.p);
      return C.allowed(cs, co, p);
    };
    // Level constraints: nothing outside C; the baseline does have such triplets (else the test shows nothing).
    int outside = 0;
    for (const GraphTriplet& t : panel->comparison()->baseline) outside += allowed(t.triplet) ? 0 : 1;
    QVERIFY(outside > 0);
    for (const GraphTriplet& t : panel->comparison()->ogsgg) QVERIFY(allowed(t.triplet));
    const int counted16 = static_cast<int>(std::count_if(panel->comparison()->ogsgg.begin(), panel->comparison()->ogsgg.end(),
                                                         [](const GraphTriplet& t) { return !t.triplet.implied; }));
    QCOMPARE(counted16, 16);

    // Level axioms: no functional subject twice, no inverse-functional object twice, no asymmetric pair both ways.
    panel->setLevel(PostLevel::Axioms);
    panel->setGraphConstraint(ds.predicates.size());
    std::map<std::pair<int, int>, int> subjectUses, objectUses;
    std::set<std::tuple<int, int, int>> seen;
    for (const GraphTriplet& t : panel->comparison()->ogsgg) {
      const ObjectProperty& p = onto.property(binding.ontologyProperty(t.triplet.p));
      if (p.has(Characteristic::Functional)) QVERIFY((++subjectUses[std::make_pair(t.triplet.p, t.triplet.s)]) == 1);
      if (p.has(Characteristic::InverseFunctional)) QVERIFY((++objectUses[std::make_pair(t.triplet.p, t.triplet.o)]) == 1);
      if (p.has(Characteristic::Asymmetric)) QVERIFY(!seen.count(std::make_tuple(t.triplet.o, t.triplet.p, t.triplet.s)));
      seen.insert({t.triplet.s, t.triplet.p, t.triplet.o});
    }
    // K changes the graph and the metrics.
    auto matched = [&] {
      return std::count_if(panel->comparison()->ogsgg.begin(), panel->comparison()->ogsgg.end(), [](const GraphTriplet& t) { return t.matched; });
    };
    const auto matched16 = matched();
    const double r16 = panel->comparison()->ogsggMetrics.recallK1;
    panel->setK(100);
    QVERIFY(panel->comparison()->ogsgg.size() > static_cast<size_t>(counted16));
    QVERIFY(matched() > matched16);
    QVERIFY(panel->comparison()->ogsggMetrics.recallK1 != r16);  // (R@K divides by min(K, |GT|): it may go either way)
    QVERIFY(panel->view()->metricsTable()->item(0, 1)->text().toDouble() == QString::number(panel->comparison()->ogsggMetrics.recallK1, 'f', 1).toDouble());
    QVERIFY(!panel->view()->captionsBox()->toPlainText().isEmpty());

    // Exports: Turtle back through RdfGraph, every object an individual of its class; DOT, SVG, PNG, scores.
    QTemporaryDir tmp;
    QString error;
    QVERIFY2(panel->exportTurtle(tmp.filePath(QStringLiteral("scene.ttl")), &error), qPrintable(error));
    auto rdf = RdfGraph::parseFile(tmp.filePath(QStringLiteral("scene.ttl")).toStdString());
    QVERIFY2(rdf, rdf ? "" : rdf.error().what().c_str());
    const TermId type = rdf->findIri("http://www.w3.org/1999/02/22-rdf-syntax-ns#type");
    int typed = 0;
    for (size_t i = 0; i < g.objects.size(); ++i) {
      const std::string cls = onto.cls(binding.ontologyClass(g.objects[i].cls)).iri;
      for (const RdfTriple& t : rdf->triples())
        if (t.p == type && rdf->term(t.o).value == cls && rdf->term(t.s).value.find("urn:ogsgg:scene:4:") == 0) {
          ++typed;
          break;
        }
    }
    QCOMPARE(typed, static_cast<int>(g.objects.size()));
    for (const char* name : {"og.dot", "og.svg", "og.png"}) QVERIFY2(panel->view()->ogsggView()->save(tmp.filePath(QString::fromLatin1(name)), &error), qPrintable(error));
    QVERIFY(QFile(tmp.filePath(QStringLiteral("og.svg"))).size() > 500);
    QVERIFY(panel->runner()->exportScores(tmp.filePath(QStringLiteral("scores.zip")), &error));
  }

  // What the studio shows for an image is what `ogsgg inspect` writes for it, byte for byte.
  // File → Import Predictions: a model's own output, drawn on its boxes (tests/data/scenes/kitchen-sgb: a person, chair 1
  // and chair 2 elsewhere); F5 shows it; the constraints level prunes chair 1 sitting on the person.
  void importedPredictionsAreDrawnOnTheirBoxes() {
    QTemporaryDir tmp;
    MainWindow w;
    QVERIFY(openKitchenSgb(w, tmp));  // person 1 sitting on chair 1
    PredictPanel* panel = w.predictPanel();
    panel->setLevel(PostLevel::Constraints);
    QString error;
    QVERIFY2(panel->runner()->importPredictions(repo("tests/data/scenes/kitchen-sgb/custom_prediction.json"), &error), qPrintable(error));
    predictAndWait(panel);
    QVERIFY(panel->comparison().has_value());
    QCOMPARE(panel->view()->ogsggView()->graph().nodes.size(), size_t(3));  // the model's three boxes, not the two annotated
    bool prunedChair = false;
    for (const PrunedTriplet& t : panel->comparison()->pruned) prunedChair = prunedChair || (t.s == 1 && t.o == 0 && t.p == 7);
    QVERIFY(prunedChair);
    QVERIFY(panel->runner()->modelName().contains(QStringLiteral("custom_prediction.json")));
  }

  // The same output under the model's own names ("human", "seat", "sits on"): the Import Predictions dialog says
  // which predicates the dataset lacks; through the maps the import shows the same graph, without them nothing of
  // "sits on" is ranked and the import says so.
  void importedPredictionsGoThroughTheMaps() {
    QTemporaryDir tmp;
    MainWindow w;
    QVERIFY(openKitchenSgb(w, tmp));  // person 1 sitting on chair 1
    ImportPredictionsDialog dialog(w.document()->dataset().predicates, &w);
    auto* ok = dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
    QVERIFY(!ok->isEnabled());
    dialog.findChild<QLineEdit*>(QStringLiteral("predictionsPath"))->setText(repo("tests/data/scenes/kitchen-sgb/custom_prediction.json"));
    QVERIFY(ok->isEnabled());
    QVERIFY2(dialog.hint().contains(QStringLiteral("flying over")) && !dialog.hint().contains(QStringLiteral("sitting on")), qPrintable(dialog.hint()));
    dialog.findChild<QLineEdit*>(QStringLiteral("infoPath"))->setText(repo("tests/data/scenes/kitchen-sgb/renamed_data_info.json"));
    QVERIFY2(dialog.hint().contains(QStringLiteral("sits on, carries, flies over")) && dialog.hint().contains(QStringLiteral("not ranked")),
             qPrintable(dialog.hint()));
    const QString map = repo("tests/data/scenes/kitchen-sgb/renamed-map.toml");
    dialog.findChild<QLineEdit*>(QStringLiteral("predicateMapPath"))->setText(map);
    dialog.findChild<QLineEdit*>(QStringLiteral("classMapPath"))->setText(map);
    QVERIFY2(dialog.hint().contains(QStringLiteral("the predicate map says")), qPrintable(dialog.hint()));
    const ModelPredictionsSource source = dialog.source();
    QCOMPARE(QString::fromStdString(source.classMap), map);
    QCOMPARE(QString::fromStdString(source.mapName), QStringLiteral("teresa"));
    PredictPanel* panel = w.predictPanel();
    panel->setLevel(PostLevel::Constraints);
    QString error;
    QStringList notes;
    QVERIFY2(panel->runner()->importPredictions(source, &error, &notes), qPrintable(error));
    QVERIFY2(notes.join(QStringLiteral(";")).contains(QStringLiteral("flies over")), qPrintable(notes.join(QStringLiteral(";"))));
    const SceneGraph* g = panel->runner()->predictedImage(0);
    QVERIFY(g);
    const Vocabulary& classes = panel->runner()->predictions()->detections.classes;
    QCOMPARE(QString::fromStdString(classes.name(g->objects[0].cls)), QStringLiteral("person"));
    QCOMPARE(QString::fromStdString(classes.name(g->objects[1].cls)), QStringLiteral("chair"));
    predictAndWait(panel);
    QVERIFY(panel->comparison().has_value());
    bool prunedChair = false;
    for (const PrunedTriplet& t : panel->comparison()->pruned) prunedChair = prunedChair || (t.s == 1 && t.o == 0 && t.p == 7);
    QVERIFY(prunedChair);  // the constraints level knows the seat for a chair, and "sits on" for sitting on
    // Without the maps: the model's names are its own, nothing is ranked as "sitting on".
    ModelPredictionsSource unmapped = source;
    unmapped.predicateMap.clear();
    unmapped.classMap.clear();
    notes.clear();
    QVERIFY2(panel->runner()->importPredictions(unmapped, &error, &notes), qPrintable(error));
    QVERIFY2(notes.join(QStringLiteral(";")).contains(QStringLiteral("sits on, carries, flies over")), qPrintable(notes.join(QStringLiteral(";"))));
    // A map that names no ontology predicate is refused with the map's file named.
    std::ofstream(tmp.filePath(QStringLiteral("bad.toml")).toStdString()) << "[teresa.predicate_map]\n\"levitating\" = [\"sits on\"]\n";
    ModelPredictionsSource bad = source;
    bad.predicateMap = tmp.filePath(QStringLiteral("bad.toml")).toStdString();
    QVERIFY(!panel->runner()->importPredictions(bad, &error));
    QVERIFY2(error.contains(QStringLiteral("bad.toml")) && error.contains(QStringLiteral("levitating")), qPrintable(error));
  }

  void exportsEqualOgsggInspect() {
    MainWindow w;
    w.setCloseAnswer([] { return int(QMessageBox::Discard); });
    w.predictPanel()->runner()->setDefaultModel(repo("resources/models/embedded.safetensors"), repo("resources/vectors/wordnet-250.vec"));
    QTemporaryDir sample;
    QVERIFY(w.openProject({repo("ontologies/teresa.owl"), test::sampleDatasetCopy(sample), {}}));
    w.workspace()->setImage(5);
    PredictPanel* panel = w.predictPanel();
    panel->setK(20);
    panel->setGraphConstraint(1);
    panel->setLevel(PostLevel::Axioms);
    predictAndWait(panel);
    QVERIFY(panel->comparison().has_value());
    const QString id = QString::fromStdString(w.document()->image(5).id);
    QTemporaryDir tmp;
    QString error;
    QVERIFY2(panel->view()->baselineView()->save(tmp.filePath(QStringLiteral("studio-baseline.svg")), &error), qPrintable(error));
    QVERIFY2(panel->view()->baselineView()->save(tmp.filePath(QStringLiteral("studio-baseline.dot")), &error), qPrintable(error));
    QVERIFY2(panel->view()->ogsggView()->save(tmp.filePath(QStringLiteral("studio-ogsgg.svg")), &error), qPrintable(error));
    QVERIFY2(panel->view()->ogsggView()->save(tmp.filePath(QStringLiteral("studio-ogsgg.dot")), &error), qPrintable(error));
    QVERIFY2(panel->exportTurtle(tmp.filePath(QStringLiteral("studio-ogsgg.ttl")), &error), qPrintable(error));
    QProcess cli;
    cli.start(QStringLiteral(OGSGG_CLI), {QStringLiteral("inspect"), QStringLiteral("--ontology"), repo("ontologies/teresa.owl"), QStringLiteral("--test"),
                                          repo("sample_data/teresa-like/teresa-like.json"), QStringLiteral("--model"),
                                          repo("resources/models/embedded.safetensors"), QStringLiteral("--image"), id, QStringLiteral("--K"),
                                          QStringLiteral("20"), QStringLiteral("--k"), QStringLiteral("1"), QStringLiteral("--post"),
                                          QStringLiteral("axioms"), QStringLiteral("-o"), tmp.filePath(QStringLiteral("cli"))});
    QVERIFY(cli.waitForFinished(60000));
    QVERIFY2(cli.exitCode() == 0, cli.readAllStandardError().constData());
    auto bytes = [&](const QString& name) {
      QFile f(tmp.filePath(name));
      return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray("(missing)");
    };
    for (const char* name : {"baseline.svg", "baseline.dot", "ogsgg.svg", "ogsgg.dot", "ogsgg.ttl"}) {
      const QByteArray studio = bytes(QStringLiteral("studio-") + QLatin1String(name)), inspect = bytes(QStringLiteral("cli/") + QLatin1String(name));
      QVERIFY2(studio.size() > 100, name);
      QVERIFY2(studio == inspect, name);
    }
    // The pruned list and the captions, line for line; the metrics table's numbers.
    QStringList pruned;
    for (const QString& line : QString::fromUtf8(bytes(QStringLiteral("cli/pruned.md"))).split(QLatin1Char('\n')))
      if (line.startsWith(QStringLiteral("- "))) pruned << line.mid(2);
    QCOMPARE(pruned.size(), panel->view()->prunedList()->count());
    for (int i = 0; i < pruned.size(); ++i) QCOMPARE(panel->view()->prunedList()->item(i)->text(), pruned[i]);
    QCOMPARE(panel->view()->captionsBox()->toPlainText() + QLatin1Char('\n'), QString::fromUtf8(bytes(QStringLiteral("cli/captions.txt"))));
    const QString metrics = QString::fromUtf8(bytes(QStringLiteral("cli/metrics.md")));
    QVERIFY2(metrics.contains(QStringLiteral("| R@20, k=1 | %1 | %2 |").arg(panel->view()->metricsTable()->item(0, 0)->text(), panel->view()->metricsTable()->item(0, 1)->text())),
             qPrintable(metrics));
  }

  // Cancel says so; closing the window mid-evaluation leaves no worker writing to freed widgets (the
  // sanitizer build runs this too).
  void evaluationCancelsAndCloses() {
    {
      MainWindow w;
      w.setCloseAnswer([] { return int(QMessageBox::Discard); });
      w.predictPanel()->runner()->setDefaultModel(repo("resources/models/embedded.safetensors"), repo("resources/vectors/wordnet-250.vec"));
      QTemporaryDir sample;
      QVERIFY(w.openProject({repo("ontologies/teresa.owl"), test::sampleDatasetCopy(sample), {}}));
      QSignalSpy cancelled(w.predictPanel()->datasetEvaluation(), &DatasetEvaluationView::cancelled);
      QSignalSpy evaluated(w.predictPanel()->datasetEvaluation(), &DatasetEvaluationView::evaluated);
      w.predictPanel()->datasetEvaluation()->cancel();  // before it starts: a stale cancel must not stop the next run
      w.predictPanel()->datasetEvaluation()->evaluate();
      QVERIFY(w.predictPanel()->datasetEvaluation()->isRunning());
      w.predictPanel()->datasetEvaluation()->cancel();  // lands long before the worker's first image is done
      QTRY_VERIFY_WITH_TIMEOUT(cancelled.count() + evaluated.count() == 1, 30000);
      QCOMPARE(cancelled.count(), 1);
      QVERIFY(!w.predictPanel()->datasetEvaluation()->isRunning());
    }
    for (int run = 0; run < 3; ++run) {
      auto* w = new MainWindow;
      w->setCloseAnswer([] { return int(QMessageBox::Discard); });
      w->predictPanel()->runner()->setDefaultModel(repo("resources/models/embedded.safetensors"), repo("resources/vectors/wordnet-250.vec"));
      QTemporaryDir sample;
      QVERIFY(w->openProject({repo("ontologies/teresa.owl"), test::sampleDatasetCopy(sample), {}}));
      w->predictPanel()->datasetEvaluation()->evaluate();
      QTest::qWait(run * 20);
      w->close();
      delete w;  // the panel stops and joins its worker
      QTest::qWait(50);  // queued progress updates for the deleted bar are dropped, not delivered
    }
  }

  void datasetEvaluationEqualsTheCli() {
    MainWindow w;
    w.setCloseAnswer([] { return int(QMessageBox::Discard); });
    w.predictPanel()->runner()->setDefaultModel(repo("resources/models/embedded.safetensors"), repo("resources/vectors/wordnet-250.vec"));
    QTemporaryDir sample;
    QVERIFY(w.openProject({repo("ontologies/teresa.owl"), test::sampleDatasetCopy(sample), {}}));
    QSignalSpy done(w.predictPanel()->datasetEvaluation(), &DatasetEvaluationView::evaluated);
    w.predictPanel()->datasetEvaluation()->evaluate();
    QVERIFY(done.wait(60000));
    QTemporaryDir tmp;
    const QString report = tmp.filePath(QStringLiteral("cli.md"));
    QProcess cli;
    cli.start(QStringLiteral(OGSGG_CLI), {QStringLiteral("evaluate"), QStringLiteral("--ontology"), repo("ontologies/teresa.owl"), QStringLiteral("--test"),
                                          repo("sample_data/teresa-like/teresa-like.json"), QStringLiteral("--model"),
                                          repo("resources/models/embedded.safetensors"), QStringLiteral("-o"), report});
    QVERIFY(cli.waitForFinished(120000));
    QCOMPARE(cli.exitCode(), 0);
    QFile f(report);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QString expected = QString::fromUtf8(f.readAll());
    QVERIFY(expected.contains(QStringLiteral("R@K (k = 1) @20")));
    QCOMPARE(w.predictPanel()->datasetEvaluation()->report(), expected);
  }
};

QTEST_MAIN(PredictTest)
#include "predict_test.moc"
