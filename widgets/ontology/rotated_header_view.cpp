#include "widgets/ontology/rotated_header_view.h"

#include <QPainter>

namespace ogsgg {

RotatedHeaderView::RotatedHeaderView(QWidget* parent) : QHeaderView(Qt::Horizontal, parent) {}

void RotatedHeaderView::paintSection(QPainter* painter, const QRect& rect, int logicalIndex) const {
  painter->save();
  QHeaderView::paintSection(painter, rect, -1);  // background and frame only
  painter->restore();
  const QString text = model() ? model()->headerData(logicalIndex, orientation(), Qt::DisplayRole).toString() : QString();
  painter->save();
  painter->translate(rect.left() + rect.width() / 2 + fontMetrics().ascent() / 2 - 1, rect.bottom() - 4);
  painter->rotate(-90);
  painter->drawText(0, 0, text);
  painter->restore();
}

QSize RotatedHeaderView::sizeHint() const {
  int longest = 0;
  if (model())
    for (int i = 0; i < count(); ++i)
      longest = std::max(longest, fontMetrics().horizontalAdvance(model()->headerData(i, orientation(), Qt::DisplayRole).toString()));
  return {QHeaderView::sizeHint().width(), longest + 12};
}

}  // namespace ogsgg
