#include "widgets/ontology/ontology_panel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QListWidget>
#include <QSplitter>
#include <QTabWidget>
#include <QTableView>
#include <QTreeView>
#include <QVBoxLayout>

#include "widgets/ontology/class_tree_model.h"
#include "widgets/ontology/constraint_matrix_model.h"
#include "widgets/ontology/import_tree_widget.h"
#include "widgets/ontology/predicate_table_model.h"
#include "widgets/ontology/restriction_list_widget.h"
#include "widgets/ontology/rotated_header_view.h"

namespace ogsgg {

OntologyPanel::OntologyPanel(QWidget* parent)
    : QWidget(parent),
      m_classModel(new ClassTreeModel(this)),
      m_predicateModel(new PredicateTableModel(this)),
      m_matrixModel(new ConstraintMatrixModel(this)),
      m_classView(new QTreeView),
      m_predicateView(new QTableView),
      m_matrixView(new QTableView),
      m_predicateBox(new QComboBox),
      m_matrixSummary(new QLabel),
      m_notes(new QListWidget),
      m_imports(new ImportTreeWidget),
      m_restrictions(new RestrictionListWidget),
      m_semanticsBox(new QComboBox),
      m_tabs(new QTabWidget) {
  m_semanticsBox->setObjectName(QStringLiteral("semantics"));
  m_semanticsBox->addItem(tr("restrictions"), static_cast<int>(Semantics::Restrictions));
  m_semanticsBox->addItem(tr("paper"), static_cast<int>(Semantics::Paper));
  m_semanticsBox->setToolTip(tr("restrictions: domain, range and characteristics as the paper, plus the class restrictions (\u2200 and \u2264 0 clear "
                                "cells of C, \u2264 1 is functional for the class's members) and property chains.\npaper: the paper's axioms only.\n"
                                "Validation, the predict view and dataset evaluation follow this choice."));
  m_classView->setObjectName(QStringLiteral("classTree"));
  m_classView->setModel(m_classModel);
  m_classView->setColumnHidden(ClassTreeModel::Iri, true);
  m_classView->setHeaderHidden(false);

  m_predicateView->setObjectName(QStringLiteral("predicateTable"));
  m_predicateView->setModel(m_predicateModel);
  m_predicateView->setSelectionBehavior(QAbstractItemView::SelectRows);
  m_predicateView->setSelectionMode(QAbstractItemView::SingleSelection);
  m_predicateView->horizontalHeader()->setStretchLastSection(true);
  m_predicateView->verticalHeader()->hide();

  m_matrixView->setObjectName(QStringLiteral("constraintMatrix"));
  m_matrixView->setHorizontalHeader(new RotatedHeaderView(m_matrixView));
  m_matrixView->setModel(m_matrixModel);
  m_matrixView->horizontalHeader()->setDefaultSectionSize(24);
  m_matrixView->horizontalHeader()->setSectionResizeMode(QHeaderView::Fixed);
  m_matrixView->verticalHeader()->setDefaultSectionSize(22);
  m_matrixView->setToolTip(tr("Rows: subject class. Columns: object class."));
  m_predicateBox->setObjectName(QStringLiteral("matrixPredicate"));
  m_notes->setObjectName(QStringLiteral("ontologyNotes"));
  m_notes->setWordWrap(true);

  auto* matrixPane = new QWidget;
  auto* matrixLayout = new QVBoxLayout(matrixPane);
  auto* pickRow = new QHBoxLayout;
  pickRow->addWidget(new QLabel(tr("Constraint tensor C for")));
  pickRow->addWidget(m_predicateBox);
  pickRow->addWidget(m_matrixSummary, 1);
  pickRow->addWidget(new QLabel(tr("Semantics")));
  pickRow->addWidget(m_semanticsBox);
  matrixLayout->addLayout(pickRow);
  matrixLayout->addWidget(m_matrixView, 1);
  matrixLayout->setContentsMargins(0, 0, 0, 0);

  auto* predicatesSplit = new QSplitter(Qt::Vertical);
  predicatesSplit->addWidget(m_predicateView);
  predicatesSplit->addWidget(matrixPane);
  predicatesSplit->setStretchFactor(1, 2);
  m_tabs->addTab(predicatesSplit, tr("Predicates"));
  m_tabs->addTab(m_notes, tr("Notes"));
  m_tabs->addTab(m_imports, tr("Imports"));
  m_tabs->addTab(m_restrictions, tr("Restrictions"));

  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(m_classView);
  split->addWidget(m_tabs);
  split->setStretchFactor(1, 3);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(split);
  layout->setContentsMargins(0, 0, 0, 0);

  connect(m_predicateBox, &QComboBox::currentIndexChanged, this, &OntologyPanel::selectPredicate);
  connect(m_semanticsBox, &QComboBox::currentIndexChanged, this, [this] {
    const auto chosen = static_cast<Semantics>(m_semanticsBox->currentData().toInt());
    setSemantics(chosen);
    emit semanticsChosen(chosen);
  });
  connect(m_predicateView->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current) { selectPredicate(current.row()); });
}

void OntologyPanel::rebuildTensor() {
  auto tensor = m_ontology ? std::make_shared<const ConstraintTensor>(ConstraintTensor::build(*m_ontology, m_ontology->ownClasses(), m_semantics))
                           : std::shared_ptr<const ConstraintTensor>();
  const int predicate = m_matrixModel->predicate();
  m_matrixModel->setTensor(m_ontology, tensor);
  m_matrixModel->setPredicate(predicate);
}

void OntologyPanel::setSemantics(Semantics semantics) {
  {
    const QSignalBlocker block(m_semanticsBox);
    m_semanticsBox->setCurrentIndex(m_semanticsBox->findData(static_cast<int>(semantics)));
  }
  if (semantics == m_semantics) return;
  m_semantics = semantics;
  const int predicate = m_matrixModel->predicate();
  rebuildTensor();
  selectPredicate(predicate);
}

void OntologyPanel::setOntology(std::shared_ptr<const Ontology> ontology) {
  m_ontology = ontology;
  m_classModel->setOntology(ontology);
  m_classView->expandAll();
  m_classView->resizeColumnToContents(ClassTreeModel::Label);
  m_predicateModel->setOntology(ontology);
  m_predicateView->resizeColumnsToContents();
  rebuildTensor();
  m_matrixView->horizontalHeader()->updateGeometry();
  {
    const QSignalBlocker block(m_predicateBox);
    m_predicateBox->clear();
    if (ontology)
      for (const ObjectProperty& p : ontology->properties()) m_predicateBox->addItem(QString::fromStdString(p.label));
  }
  m_notes->clear();
  if (ontology)
    for (const OntologyNote& n : ontology->report()) {
      auto* item = new QListWidgetItem(QString::fromStdString(n.text()));
      item->setForeground(n.kind == OntologyNote::Kind::Warning ? QColor(0xb0, 0x50, 0x00) : QColor(0x50, 0x50, 0x50));
      m_notes->addItem(item);
    }
  m_tabs->setTabText(1, tr("Notes (%1)").arg(m_notes->count()));
  m_imports->setOntology(ontology.get());
  const int importCount = ontology ? static_cast<int>(ontology->imports().size()) - 1 : 0;
  m_tabs->setTabText(2, m_imports->unresolvedCount() > 0 ? tr("Imports (%1, %2 unresolved)").arg(importCount).arg(m_imports->unresolvedCount())
                                                         : tr("Imports (%1)").arg(importCount));
  m_restrictions->setOntology(ontology.get());
  const int classes = m_restrictions->classCount(), chains = m_restrictions->chainCount();
  m_tabs->setTabText(3, tr("Restrictions (%1 %2, %3 %4)")
                            .arg(classes)
                            .arg(classes == 1 ? tr("class") : tr("classes"))
                            .arg(chains)
                            .arg(chains == 1 ? tr("chain") : tr("chains")));
  selectPredicate(ontology && ontology->propertyCount() > 0 ? 0 : -1);
}

void OntologyPanel::selectPredicate(int predicate) {
  if (predicate < 0 || predicate >= m_predicateModel->rowCount()) {
    m_matrixSummary->clear();
    return;
  }
  m_matrixModel->setPredicate(predicate);
  if (m_predicateBox->currentIndex() != predicate) m_predicateBox->setCurrentIndex(predicate);
  if (m_predicateView->currentIndex().row() != predicate) m_predicateView->selectRow(predicate);
  const int n = m_matrixModel->rowCount();
  const int cleared = m_matrixModel->clearedCount();
  m_matrixSummary->setText(cleared > 0 ? tr("%1 of %2 subject-object pairs allowed; %3 more cleared by class restrictions (amber)")
                                             .arg(m_matrixModel->allowedCount())
                                             .arg(n * n)
                                             .arg(cleared)
                                       : tr("%1 of %2 subject-object pairs allowed").arg(m_matrixModel->allowedCount()).arg(n * n));
}

}  // namespace ogsgg
