#pragma once
// Draws a laid-out scene graph (GraphLayout) in Qt: nodes coloured like their boxes, edges green when
// the annotation has them, red when not, dashed grey when implied. Hovering an edge reports its pair.

#include <QGraphicsView>

#include "widgets/predict/graph_layout.h"

namespace ogsgg {

class SceneGraphView : public QGraphicsView {
  Q_OBJECT
 public:
  explicit SceneGraphView(QWidget* parent = nullptr);
  void setGraph(const GraphLayout& layout);
  const GraphLayout& graph() const { return m_layout; }
  QImage toImage(double scale = 2.0) const;

 signals:
  void edgeHovered(int subject, int object);  // −1, −1 when leaving

 protected:
  void mouseMoveEvent(QMouseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  GraphLayout m_layout;
};

}  // namespace ogsgg
