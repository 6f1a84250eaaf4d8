#include "widgets/review/review_table_model.h"

#include <QColor>

#include "core/curate/review_report.h"

namespace ogsgg {

void ReviewTableModel::setFindings(std::vector<const Finding*> findings, const Dataset* reviewed) {
  beginResetModel();
  m_rows = std::move(findings);
  m_reviewed = reviewed;
  endResetModel();
}

QVariant ReviewTableModel::data(const QModelIndex& index, int role) const {
  const Finding* f = finding(index.row());
  if (!f || !m_reviewed) return {};
  const SceneGraph& g = m_reviewed->images.at(f->image);
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case Score: return QString::number(f->score, 'f', 2);
      case Kind: return QString::fromLatin1(findingKindName(f->kind));
      case Image: return QString::fromStdString(g.id);
      case Evidence: return QString::fromStdString(f->evidence);
      case Fix: return QString::fromStdString(fixText(*m_reviewed, g, f->fix));
    }
  }
  if (role == Qt::ToolTipRole) return QString::fromStdString(f->evidence);
  if (role == Qt::ForegroundRole && index.column() == Kind)
    return f->kind == FindingKind::Violation ? QColor(190, 30, 30) : f->kind == FindingKind::Missing ? QColor(30, 110, 190) : QVariant();
  if (role == Qt::TextAlignmentRole && index.column() == Score) return int(Qt::AlignRight | Qt::AlignVCenter);
  return {};
}

QVariant ReviewTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Score: return tr("Score");
    case Kind: return tr("Kind");
    case Image: return tr("Image");
    case Evidence: return tr("Evidence");
    case Fix: return tr("Fix (A)");
  }
  return {};
}

}  // namespace ogsgg
