// The studio's ontology window, driven as a user would: open teresa.owl, read the class tree,
// the predicate table, and the constraint matrix of a chosen predicate.

#include <QAbstractItemModelTester>
#include <QComboBox>
#include <QLabel>
#include <QListWidget>
#include <QTableView>
#include <QTest>

#include "tests/widgets/gui_test_support.h"
#include "widgets/ontology/class_tree_model.h"
#include "widgets/ontology/constraint_matrix_model.h"
#include "widgets/ontology/import_tree_widget.h"
#include "widgets/ontology/ontology_panel.h"
#include "widgets/ontology/predicate_table_model.h"
#include "widgets/ontology/restriction_list_widget.h"
#include "widgets/annotate/annotation_document.h"
#include "widgets/shell/main_window.h"

using namespace ogsgg;

namespace {

QString repo(const char* relative) { return QStringLiteral(OGSGG_SOURCE_DIR "/") + QString::fromUtf8(relative); }

int countItems(const QAbstractItemModel* m, const QModelIndex& parent = {}) {
  int n = 0;
  for (int r = 0; r < m->rowCount(parent); ++r) n += 1 + countItems(m, m->index(r, 0, parent));
  return n;
}

int rowOf(const QAbstractItemModel* m, const QString& text) {
  for (int r = 0; r < m->rowCount(); ++r)
    if (m->index(r, 0).data().toString() == text) return r;
  return -1;
}

}  // namespace

class OntologyWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { test::hermeticGuiTest("ontology_window"); }
  void opensTeresaAndShowsClassesAndPredicates() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY2(w.openOntology(repo("ontologies/teresa.owl")), qPrintable(w.lastError()));
    OntologyPanel* panel = w.ontologyPanel();
    QAbstractItemModelTester classTester(panel->classModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    QAbstractItemModelTester predTester(panel->predicateModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    QAbstractItemModelTester matrixTester(panel->matrixModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);

    QCOMPARE(panel->classModel()->classCount(), 18);
    QCOMPARE(countItems(panel->classModel()), 18);  // a tree: every class once
    QCOMPARE(panel->classModel()->rowCount(), 3);   // furniture, grabbable object, person
    const QModelIndex furniture = panel->classModel()->index(0, 0);
    QCOMPARE(furniture.data().toString(), QStringLiteral("furniture"));
    QCOMPARE(panel->classModel()->rowCount(furniture), 10);

    QCOMPARE(panel->predicateModel()->rowCount(), 8);
    const int sittingOn = rowOf(panel->predicateModel(), QStringLiteral("sitting on"));
    QVERIFY(sittingOn >= 0);
    auto cell = [&](int col) { return panel->predicateModel()->index(sittingOn, col).data().toString(); };
    QCOMPARE(cell(PredicateTableModel::Characteristics), QStringLiteral("functional, inverse functional"));
    QCOMPARE(cell(PredicateTableModel::Domain), QStringLiteral("person"));
    QCOMPARE(cell(PredicateTableModel::Range), QStringLiteral("chair"));
    const int behind = rowOf(panel->predicateModel(), QStringLiteral("behind"));
    QCOMPARE(panel->predicateModel()->index(behind, PredicateTableModel::Inverse).data().toString(), QStringLiteral("in front of"));
    QCOMPARE(w.findChild<QListWidget*>(QStringLiteral("ontologyNotes"))->count(), 0);
  }

  void clickingAPredicateShowsItsMatrix() {
    MainWindow w;
    w.show();
    QVERIFY(w.openOntology(repo("ontologies/teresa.owl")));
    auto* table = w.findChild<QTableView*>(QStringLiteral("predicateTable"));
    QVERIFY(table);
    const int sittingOn = rowOf(table->model(), QStringLiteral("sitting on"));
    const QRect rect = table->visualRect(table->model()->index(sittingOn, 0));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, rect.center());
    ConstraintMatrixModel* matrix = w.ontologyPanel()->matrixModel();
    QCOMPARE(matrix->predicate(), sittingOn);
    QCOMPARE(w.findChild<QComboBox*>(QStringLiteral("matrixPredicate"))->currentText(), QStringLiteral("sitting on"));
    QCOMPARE(matrix->allowedCount(), 1);  // person sitting on chair, and nothing else
    int personRow = -1, chairCol = -1;
    for (int i = 0; i < matrix->rowCount(); ++i) {
      if (matrix->headerData(i, Qt::Vertical).toString() == QStringLiteral("person")) personRow = i;
      if (matrix->headerData(i, Qt::Horizontal).toString() == QStringLiteral("chair")) chairCol = i;
    }
    QVERIFY(personRow >= 0 && chairCol >= 0);
    QCOMPARE(matrix->index(personRow, chairCol).data().toString(), QStringLiteral("\u2713"));
    QVERIFY(matrix->index(chairCol, personRow).data().toString().isEmpty());

    // The predicate picker drives the same matrix.
    auto* box = w.findChild<QComboBox*>(QStringLiteral("matrixPredicate"));
    box->setCurrentIndex(rowOf(table->model(), QStringLiteral("next to")));
    QCOMPARE(matrix->allowedCount(), 18 * 18);
  }

  void restrictionsAreListedAndClearCellsUntilThePapersSemanticsIsChosen() {
    MainWindow w;
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY2(w.openOntology(repo("tests/data/ontology/kitchen-restrictions.ttl")), qPrintable(w.lastError()));
    OntologyPanel* panel = w.ontologyPanel();
    // The Restrictions tab: drawer (∀ and ∃ hasPart.handle) and person (≤ 1 sitting on), then the chain.
    RestrictionListWidget* list = panel->restrictionList();
    QCOMPARE(list->classCount(), 2);
    QCOMPARE(list->chainCount(), 1);
    QList<QTreeWidgetItem*> drawer = list->findItems(QStringLiteral("drawer"), Qt::MatchExactly);
    QCOMPARE(drawer.size(), 1);
    QCOMPARE(drawer[0]->childCount(), 2);
    QCOMPARE(drawer[0]->child(0)->text(RestrictionListWidget::Restriction), QStringLiteral("\u2200 has part.handle"));
    QCOMPARE(drawer[0]->child(0)->text(RestrictionListWidget::Use), QStringLiteral("prunes"));
    QCOMPARE(drawer[0]->child(1)->text(RestrictionListWidget::Use), QStringLiteral("expected"));
    QVERIFY(drawer[0]->child(0)->text(RestrictionListWidget::Where).startsWith(QStringLiteral("kitchen-restrictions.ttl:")));
    QList<QTreeWidgetItem*> chains = list->findItems(QStringLiteral("Property chains"), Qt::MatchExactly);
    QCOMPARE(chains.size(), 1);
    QCOMPARE(chains[0]->child(0)->text(0), QStringLiteral("on \u2218 in \u2291 in"));
    QVERIFY(w.findChild<QListWidget*>(QStringLiteral("ontologyNotes"))->count() == 0);  // everything was used

    // The matrix of "has part": drawer → knob cleared by the ∀, with the restriction and its line in the tooltip.
    auto* box = w.findChild<QComboBox*>(QStringLiteral("matrixPredicate"));
    box->setCurrentIndex(box->findText(QStringLiteral("has part")));
    ConstraintMatrixModel* matrix = panel->matrixModel();
    int drawerRow = -1, knobCol = -1, handleCol = -1;
    for (int i = 0; i < matrix->rowCount(); ++i) {
      const QString label = matrix->headerData(i, Qt::Vertical).toString();
      if (label == QStringLiteral("drawer")) drawerRow = i;
      if (label == QStringLiteral("knob")) knobCol = i;
      if (label == QStringLiteral("handle")) handleCol = i;
    }
    QVERIFY(drawerRow >= 0 && knobCol >= 0 && handleCol >= 0);
    const int n = matrix->rowCount();
    QCOMPARE(matrix->clearedCount(), n - 1);  // drawer → everything but a handle
    QCOMPARE(matrix->allowedCount(), n * n - (n - 1));
    const QString tip = matrix->index(drawerRow, knobCol).data(Qt::ToolTipRole).toString();
    QVERIFY2(tip.contains(QStringLiteral("the class restriction \u2200 has part.handle on drawer (")) && tip.contains(QStringLiteral("the object is a knob")),
             qPrintable(tip));
    QCOMPARE(matrix->index(drawerRow, handleCol).data().toString(), QStringLiteral("\u2713"));

    // Choose "paper" with the keyboard in the Semantics box: the studio's document follows, the cell is allowed again.
    auto* semantics = w.findChild<QComboBox*>(QStringLiteral("semantics"));
    QVERIFY(semantics);
    semantics->setFocus();
    QTest::keyClick(semantics, Qt::Key_Down);
    QCOMPARE(semantics->currentText(), QStringLiteral("paper"));
    QCOMPARE(w.document()->semantics(), Semantics::Paper);
    QCOMPARE(panel->semantics(), Semantics::Paper);
    QCOMPARE(matrix->clearedCount(), 0);
    QCOMPARE(matrix->index(drawerRow, knobCol).data().toString(), QStringLiteral("\u2713"));
    QCOMPARE(matrix->predicate(), box->currentIndex());  // the chosen predicate stays
    QTest::keyClick(semantics, Qt::Key_Up);
    QCOMPARE(w.document()->semantics(), Semantics::Restrictions);
    QCOMPARE(matrix->clearedCount(), n - 1);
  }

  // Open Dataset on a Label Studio export of two annotators asks whose annotations to open.
  void aLabelStudioExportOfTwoAnnotatorsAsksWhose() {
    MainWindow w;
    w.show();
    QStringList asked;
    w.setAnnotatorAnswer([&](const QStringList& names) {
      asked = names;
      return names.back();
    });
    QVERIFY2(w.openProject({{}, repo("tests/data/scenes/kitchen-label-studio.json"), {}}), qPrintable(w.lastError()));
    QCOMPARE(asked, (QStringList{QStringLiteral("1"), QStringLiteral("lead@example.org")}));
    QCOMPARE(w.document()->imageCount(), 1);
    QCOMPARE(w.document()->image(0).triplets.size(), size_t(3));
    w.setAnnotatorAnswer([](const QStringList&) { return QString(); });  // cancelled: nothing opens, nothing changes
    QVERIFY(!w.openProject({{}, repo("tests/data/scenes/kitchen-label-studio.json"), {}}));
    QCOMPARE(w.document()->imageCount(), 1);
  }

  void badFileShowsAnErrorAndKeepsTheOntology() {
    MainWindow w;
    w.show();
    QVERIFY(w.openOntology(repo("ontologies/teresa.owl")));
    QVERIFY(!w.openOntology(QStringLiteral("/nonexistent/file.owl")));
    QVERIFY(w.lastError().contains(QStringLiteral("no such file")));
    auto* banner = w.findChild<QLabel*>(QStringLiteral("errorBanner"));
    QVERIFY(banner->isVisible());
    QVERIFY(banner->text().contains(QStringLiteral("/nonexistent/file.owl")));
    QCOMPARE(w.ontologyPanel()->predicateModel()->rowCount(), 8);
  }

  void showsWarningsOfAFlawedOntology() {
    MainWindow w;
    w.show();
    QVERIFY(w.openOntology(repo("tests/data/ontology/flawed.ttl")));
    auto* notes = w.findChild<QListWidget*>(QStringLiteral("ontologyNotes"));
    QCOMPARE(notes->count(), 2);
    QVERIFY(notes->item(0)->text().contains(QStringLiteral("never declared")) ||
            notes->item(1)->text().contains(QStringLiteral("never declared")));
  }

  void showsTheImportTreeAndTheUnresolvedImport() {
    MainWindow w;
    w.show();
    QVERIFY2(w.openOntology(repo("tests/data/ontology/modular/top.ttl")), qPrintable(w.lastError()));
    ImportTreeWidget* tree = w.ontologyPanel()->importTree();
    QCOMPARE(tree->topLevelItemCount(), 1);
    QTreeWidgetItem* top = tree->topLevelItem(0);
    QCOMPARE(top->text(0), QStringLiteral("http://example.org/modular/top"));
    QCOMPARE(top->childCount(), 3);  // middle, extra, missing
    QCOMPARE(tree->unresolvedCount(), 1);
    QTreeWidgetItem* missing = top->child(2);
    QCOMPARE(missing->text(1), QStringLiteral("unresolved"));
    QVERIFY(missing->childCount() >= 2);  // the places searched
    QVERIFY(missing->child(0)->text(2).contains(QStringLiteral("catalog-v001.xml")));
    QCOMPARE(top->child(0)->child(0)->text(0), QStringLiteral("http://example.org/modular/core-ontology"));
    // The class tree shows imported classes too; the matrix uses the main file's own classes.
    QCOMPARE(w.ontologyPanel()->classModel()->classCount(), 14);
    QCOMPARE(w.ontologyPanel()->matrixModel()->rowCount(), 3);
  }
};

QTEST_MAIN(OntologyWindowTest)
#include "ontology_window_test.moc"
