#pragma once
// One row per object property: characteristics, inverse, superproperties, effective domain and range.

#include <memory>

#include <QAbstractTableModel>

#include "core/ontology/ontology.h"

namespace ogsgg {

class PredicateTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { Label, Characteristics, Inverse, SuperProperties, Domain, Range, ColumnCount };
  explicit PredicateTableModel(QObject* parent = nullptr);

  void setOntology(std::shared_ptr<const Ontology> ontology);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

 private:
  std::shared_ptr<const Ontology> m_ontology;
};

}  // namespace ogsgg
