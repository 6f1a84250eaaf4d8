#pragma once
// Draws a laid-out scene graph (core/inspect's SceneGraphLayout) in Qt: nodes coloured like their boxes, edges green when
// the annotation has them, red when not, dashed grey when implied. Hovering an edge reports its pair.

#include <QGraphicsView>

#include "core/inspect/scene_graph_layout.h"

namespace ogsgg {

class SceneGraphView : public QGraphicsView {
  Q_OBJECT
 public:
  explicit SceneGraphView(QWidget* parent = nullptr);
  void setGraph(const SceneGraphLayout& layout);
  const SceneGraphLayout& graph() const { return m_layout; }
  QImage toImage(double scale = 2.0) const;
  /** Saves the graph by the file's extension: .dot and .svg as core lays them out (what `ogsgg inspect`
   *  writes), .png as drawn here at twice the size. Atomic; false with a message naming the file on failure. */
  bool save(const QString& path, QString* error) const;

 signals:
  void edgeHovered(int subject, int object);  // −1, −1 when leaving

 protected:
  void mouseMoveEvent(QMouseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  SceneGraphLayout m_layout;
};

}  // namespace ogsgg
