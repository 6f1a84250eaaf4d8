#pragma once
// For one predicate p, the subject x object slice C[.][.][p] of the constraint tensor (OG-SGG §3.3).

#include <memory>

#include <QAbstractTableModel>

#include "core/ontology/constraint_tensor.h"

namespace ogsgg {

class ConstraintMatrixModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  explicit ConstraintMatrixModel(QObject* parent = nullptr);

  void setTensor(std::shared_ptr<const Ontology> ontology, std::shared_ptr<const ConstraintTensor> tensor);
  void setPredicate(int predicate);
  int predicate() const { return m_predicate; }
  /** Allowed cells of the current slice. */
  int allowedCount() const;
  /** Cells of the slice that domain and range allow and a class restriction clears. */
  int clearedCount() const;

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

 private:
  std::shared_ptr<const Ontology> m_ontology;
  std::shared_ptr<const ConstraintTensor> m_tensor;
  int m_predicate = -1;
};

}  // namespace ogsgg
