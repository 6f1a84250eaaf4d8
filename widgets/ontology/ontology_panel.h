#pragma once
// The ontology at a glance: class tree, predicate table and, for the chosen predicate, the
// subject x object matrix of the constraint tensor C; plus the loader's warnings and unsupported constructs.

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

class OntologyPanel : public QWidget {
  Q_OBJECT
 public:
  explicit OntologyPanel(QWidget* parent = nullptr);

  void setOntology(std::shared_ptr<const Ontology> ontology);
  void selectPredicate(int predicate);

  ClassTreeModel* classModel() const { return m_classModel; }
  PredicateTableModel* predicateModel() const { return m_predicateModel; }
  ConstraintMatrixModel* matrixModel() const { return m_matrixModel; }
  ImportTreeWidget* importTree() const { return m_imports; }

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
  QTabWidget* m_tabs;
};

}  // namespace ogsgg
