#pragma once
// A horizontal header that writes its labels upwards, so a class x class matrix keeps narrow columns.

#include <QHeaderView>

namespace ogsgg {

class RotatedHeaderView : public QHeaderView {
  Q_OBJECT
 public:
  explicit RotatedHeaderView(QWidget* parent = nullptr);

 protected:
  void paintSection(QPainter* painter, const QRect& rect, int logicalIndex) const override;
  QSize sizeHint() const override;
};

}  // namespace ogsgg
