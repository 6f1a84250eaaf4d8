#pragma once
// The rows of the Review panel: findings (pointers into the runner's last report) as score, kind, image, what it
// says and the fix it suggests.

#include <vector>

#include <QAbstractTableModel>

#include "core/curate/review.h"

namespace ogsgg {

class ReviewTableModel : public QAbstractTableModel {
  Q_OBJECT
 public:
  enum Column { Score, Kind, Image, Evidence, Fix, Columns };
  explicit ReviewTableModel(QObject* parent = nullptr) : QAbstractTableModel(parent) {}
  void setFindings(std::vector<const Finding*> findings, const Dataset* reviewed);
  const Finding* finding(int row) const { return row >= 0 && row < rowCount() ? m_rows[static_cast<size_t>(row)] : nullptr; }
  int rowCount(const QModelIndex& parent = {}) const override { return parent.isValid() ? 0 : static_cast<int>(m_rows.size()); }
  int columnCount(const QModelIndex& parent = {}) const override { return parent.isValid() ? 0 : Columns; }
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

 private:
  std::vector<const Finding*> m_rows;
  const Dataset* m_reviewed = nullptr;
};

}  // namespace ogsgg
