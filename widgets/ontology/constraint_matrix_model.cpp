#include "widgets/ontology/constraint_matrix_model.h"

#include <QBrush>
#include <QColor>

namespace ogsgg {

ConstraintMatrixModel::ConstraintMatrixModel(QObject* parent) : QAbstractTableModel(parent) {}

void ConstraintMatrixModel::setTensor(std::shared_ptr<const Ontology> ontology, std::shared_ptr<const ConstraintTensor> tensor) {
  beginResetModel();
  m_ontology = std::move(ontology);
  m_tensor = std::move(tensor);
  m_predicate = m_tensor && m_tensor->predicateCount() > 0 ? 0 : -1;
  endResetModel();
}

void ConstraintMatrixModel::setPredicate(int predicate) {
  if (!m_tensor || predicate < 0 || predicate >= m_tensor->predicateCount() || predicate == m_predicate) return;
  m_predicate = predicate;
  if (rowCount() > 0) emit dataChanged(index(0, 0), index(rowCount() - 1, columnCount() - 1));
  emit headerDataChanged(Qt::Horizontal, 0, columnCount() - 1);
}

int ConstraintMatrixModel::clearedCount() const {
  int n = 0;
  for (int s = 0; s < rowCount(); ++s)
    for (int o = 0; o < columnCount(); ++o) n += m_tensor->clearedBy(s, o, m_predicate).empty() ? 0 : 1;
  return n;
}

int ConstraintMatrixModel::allowedCount() const {
  int n = 0;
  for (int s = 0; s < rowCount(); ++s)
    for (int o = 0; o < columnCount(); ++o) n += m_tensor->allowed(s, o, m_predicate) ? 1 : 0;
  return n;
}

int ConstraintMatrixModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || !m_tensor || m_predicate < 0 ? 0 : m_tensor->classCount();
}

int ConstraintMatrixModel::columnCount(const QModelIndex& parent) const { return rowCount(parent); }

QVariant ConstraintMatrixModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || m_predicate < 0) return {};
  const bool ok = m_tensor->allowed(index.row(), index.column(), m_predicate);
  // A cell that domain and range allow and a class restriction clears is drawn apart, in amber.
  auto cleared = [&] { return !ok && !m_tensor->clearedBy(index.row(), index.column(), m_predicate).empty(); };
  switch (role) {
    case Qt::DisplayRole: return ok ? QStringLiteral("\u2713") : cleared() ? QStringLiteral("\u2205") : QString();
    case Qt::BackgroundRole: return QBrush(ok ? QColor(0x9b, 0xd7, 0x9b) : cleared() ? QColor(0xf3, 0xc9, 0x7a) : QColor(0xf4, 0xf4, 0xf4));
    case Qt::TextAlignmentRole: return int(Qt::AlignCenter);
    case Qt::ToolTipRole: {
      const auto& s = m_ontology->cls(m_tensor->ontologyClass(index.row())).label;
      const auto& o = m_ontology->cls(m_tensor->ontologyClass(index.column())).label;
      const std::string cell = "(" + s + ", " + m_ontology->property(m_predicate).label + ", " + o + ")";
      return QString::fromStdString(ok ? cell + " is allowed"
                                       : cell + " is not allowed: " + m_tensor->explain(*m_ontology, index.row(), index.column(), m_predicate));
    }
    default: return {};
  }
}

QVariant ConstraintMatrixModel::headerData(int section, Qt::Orientation, int role) const {
  // Both axes list the same classes: rows are subjects, columns objects.
  if (role != Qt::DisplayRole || !m_tensor || section < 0 || section >= m_tensor->classCount()) return {};
  return QString::fromStdString(m_ontology->cls(m_tensor->ontologyClass(section)).label);
}

}  // namespace ogsgg
