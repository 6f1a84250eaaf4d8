#include "widgets/ontology/class_tree_model.h"

#include <algorithm>
#include <functional>
#include <set>

namespace ogsgg {

ClassTreeModel::ClassTreeModel(QObject* parent) : QAbstractItemModel(parent) {}

void ClassTreeModel::setOntology(std::shared_ptr<const Ontology> ontology) {
  beginResetModel();
  m_ontology = std::move(ontology);
  build();
  endResetModel();
}

void ClassTreeModel::build() {
  m_nodes.clear();
  m_roots.clear();
  if (!m_ontology) return;
  const Ontology& onto = *m_ontology;
  const std::vector<int> declared = onto.declaredClasses();
  std::vector<std::vector<int>> children(static_cast<size_t>(onto.classCount()));
  for (int c : declared)
    for (int p : onto.cls(c).parents)
      if (onto.cls(p).declared) children[static_cast<size_t>(p)].push_back(c);
  std::set<int> onPath;  // a subclass cycle is shown once, not forever
  std::function<int(int, int, int)> add = [&](int cls, int parent, int row) {
    const int id = static_cast<int>(m_nodes.size());
    m_nodes.push_back({cls, parent, row, {}});
    onPath.insert(cls);
    for (int child : children[static_cast<size_t>(cls)]) {
      if (onPath.count(child)) continue;
      const int childRow = static_cast<int>(m_nodes[static_cast<size_t>(id)].children.size());
      const int childId = add(child, id, childRow);
      m_nodes[static_cast<size_t>(id)].children.push_back(childId);
    }
    onPath.erase(cls);
    return id;
  };
  for (int c : declared) {
    const auto& parents = onto.cls(c).parents;
    const bool root = std::none_of(parents.begin(), parents.end(), [&](int p) { return onto.cls(p).declared; });
    if (root) m_roots.push_back(add(c, -1, static_cast<int>(m_roots.size())));
  }
}

int ClassTreeModel::classAt(const QModelIndex& index) const {
  if (!index.isValid()) return -1;
  return m_nodes[static_cast<size_t>(index.internalId())].cls;
}

int ClassTreeModel::classCount() const {
  std::set<int> seen;
  for (const Node& n : m_nodes) seen.insert(n.cls);
  return static_cast<int>(seen.size());
}

QModelIndex ClassTreeModel::index(int row, int column, const QModelIndex& parent) const {
  if (row < 0 || column < 0 || column >= ColumnCount) return {};
  const std::vector<int>& list = parent.isValid() ? m_nodes[static_cast<size_t>(parent.internalId())].children : m_roots;
  if (row >= static_cast<int>(list.size())) return {};
  return createIndex(row, column, static_cast<quintptr>(list[static_cast<size_t>(row)]));
}

QModelIndex ClassTreeModel::parent(const QModelIndex& child) const {
  if (!child.isValid()) return {};
  const int p = m_nodes[static_cast<size_t>(child.internalId())].parent;
  if (p < 0) return {};
  return createIndex(m_nodes[static_cast<size_t>(p)].row, 0, static_cast<quintptr>(p));
}

int ClassTreeModel::rowCount(const QModelIndex& parent) const {
  if (parent.column() > 0) return 0;
  if (!parent.isValid()) return static_cast<int>(m_roots.size());
  return static_cast<int>(m_nodes[static_cast<size_t>(parent.internalId())].children.size());
}

int ClassTreeModel::columnCount(const QModelIndex&) const { return ColumnCount; }

QVariant ClassTreeModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || !m_ontology) return {};
  const OntologyClass& c = m_ontology->cls(classAt(index));
  if (role == Qt::DisplayRole) return QString::fromStdString(index.column() == Label ? c.label : c.iri);
  if (role == Qt::ToolTipRole) {
    QString tip = QString::fromStdString(c.iri);
    if (!c.disjoints.empty()) {
      QStringList names;
      for (int d : c.disjoints) names << QString::fromStdString(m_ontology->cls(d).label);
      tip += QStringLiteral("\ndisjoint with: ") + names.join(QStringLiteral(", "));
    }
    return tip;
  }
  return {};
}

QVariant ClassTreeModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  return section == Label ? tr("Class") : tr("IRI");
}

}  // namespace ogsgg
