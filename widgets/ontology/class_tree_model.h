#pragma once
// The ontology's named class hierarchy as a tree. A class with several parents appears under each.

#include <memory>
#include <vector>

#include <QAbstractItemModel>

#include "core/ontology/ontology.h"

namespace ogsgg {

class ClassTreeModel : public QAbstractItemModel {
  Q_OBJECT
 public:
  enum Column { Label, Iri, ColumnCount };
  explicit ClassTreeModel(QObject* parent = nullptr);

  void setOntology(std::shared_ptr<const Ontology> ontology);
  /** Ontology class index of an item, or -1. */
  int classAt(const QModelIndex& index) const;
  /** Number of distinct classes shown. */
  int classCount() const;

  QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
  QModelIndex parent(const QModelIndex& child) const override;
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

 private:
  struct Node {
    int cls = -1;
    int parent = -1;  // node index; -1 for roots
    int row = 0;
    std::vector<int> children;
  };
  void build();

  std::shared_ptr<const Ontology> m_ontology;
  std::vector<Node> m_nodes;
  std::vector<int> m_roots;
};

}  // namespace ogsgg
