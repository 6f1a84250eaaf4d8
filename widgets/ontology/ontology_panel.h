#pragma once
// The ontology at a glance: class tree, predicate table and, for the chosen predicate, the
// subject x object matrix of the constraint tensor C under the chosen semantics; the class restrictions and
// property chains; the loader's warnings and unsupported constructs.

#include <memory>

#include <QWidget>

#include "core/ontology/constraint_tensor.h"
#include "core/ontology/ontology.h"

class QComboBox;
class QLabel;
class QListWidget;
class QTabWidget;
class QTableView;
class QTreeView;

namespace ogsgg {

class ClassTreeModel;
class ConstraintMatrixModel;
class ImportTreeWidget;
class PredicateTableModel;
class RestrictionListWidget;

class OntologyPanel : public QWidget {
  Q_OBJECT
 public:
  explicit OntologyPanel(QWidget* parent = nullptr);

  void setOntology(std::shared_ptr<const Ontology> ontology);
  void selectPredicate(int predicate);
  /** Rebuilds C under `semantics` and shows it in the chooser (no signal). */
  void setSemantics(Semantics semantics);
  Semantics semantics() const { return m_semantics; }

  ClassTreeModel* classModel() const { return m_classModel; }
  PredicateTableModel* predicateModel() const { return m_predicateModel; }
  ConstraintMatrixModel* matrixModel() const { return m_matrixModel; }
  ImportTreeWidget* importTree() const { return m_imports; }
  RestrictionListWidget* restrictionList() const { return m_restrictions; }

 signals:
  /** The user chose semantics in the view's chooser. */
  void semanticsChosen(Semantics semantics);

 private:
  ClassTreeModel* m_classModel;
  PredicateTableModel* m_predicateModel;
  ConstraintMatrixModel* m_matrixModel;
  QTreeView* m_classView;
  QTableView* m_predicateView;
  QTableView* m_matrixView;
  QComboBox* m_predicateBox;
  QLabel* m_matrixSummary;
  QListWidget* m_notes;
  ImportTreeWidget* m_imports;
  RestrictionListWidget* m_restrictions;
  QComboBox* m_semanticsBox;
  QTabWidget* m_tabs;
  std::shared_ptr<const Ontology> m_ontology;
  Semantics m_semantics = Semantics::Restrictions;
  void rebuildTensor();
};

}  // namespace ogsgg
