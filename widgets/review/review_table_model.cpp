#include "widgets/review/review_table_model.h"

#include <QColor>

namespace ogsgg {

namespace {

QString objectText(const Dataset& ds, const SceneGraph& g, int k) { return QString::fromStdString(objectLabel(ds.classes, g, k)); }

QString fixText(const Dataset& ds, const SceneGraph& g, const FindingFix& fix) {
  auto triplet = [&](const Triplet& t) {
    return objectText(ds, g, t.s) + QLatin1Char(' ') + QString::fromStdString(ds.predicates.name(t.p)) + QLatin1Char(' ') + objectText(ds, g, t.o);
  };
  switch (fix.kind) {
    case FindingFix::Kind::None: return {};
    case FindingFix::Kind::SetPredicate: return ReviewTableModel::tr("make it %1").arg(triplet(fix.triplet));
    case FindingFix::Kind::Reverse: return ReviewTableModel::tr("reverse: %1").arg(triplet(fix.triplet));
    case FindingFix::Kind::AddTriplet: return ReviewTableModel::tr("add %1").arg(triplet(fix.triplet));
    case FindingFix::Kind::DeleteObject: return ReviewTableModel::tr("delete %1").arg(objectText(ds, g, fix.object));
    case FindingFix::Kind::SetClass: return ReviewTableModel::tr("make %1 a %2").arg(objectText(ds, g, fix.object), QString::fromStdString(fix.className));
  }
  return {};
}

}  // namespace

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
      case Fix: return fixText(*m_reviewed, g, f->fix);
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
