#include "widgets/predict/scene_graph_view.h"

#include <cmath>

#include <QGraphicsPathItem>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPathStroker>

namespace ogsgg {

SceneGraphView::SceneGraphView(QWidget* parent) : QGraphicsView(parent) {
  setScene(new QGraphicsScene(this));
  setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
  setMouseTracking(true);
  setBackgroundBrush(Qt::white);
}

void SceneGraphView::setGraph(const GraphLayout& layout) {
  m_layout = layout;
  QGraphicsScene* s = scene();
  s->clear();
  for (const auto& e : layout.edges) {
    const bool pruned = e.kind == GraphInput::Edge::Kind::Pruned;
    const QColor c = e.kind == GraphInput::Edge::Kind::Matched   ? QColor(44, 154, 44)
                     : e.kind == GraphInput::Edge::Kind::Implied ? QColor(122, 122, 122)
                     : pruned                                    ? QColor(230, 126, 34)
                                                                 : QColor(192, 57, 43);
    QPen pen(c, pruned ? 2.6 : 1.6);
    if (e.kind == GraphInput::Edge::Kind::Implied) pen.setStyle(Qt::DashLine);
    if (pruned) pen.setStyle(Qt::DotLine);
    QPainterPath path = e.path;
    // Arrow head from the spline's end to Graphviz's arrow point.
    const QLineF shaft(e.headFrom, e.headTo);
    if (shaft.length() > 0.5) {
      const QPointF d = (e.headTo - e.headFrom) / shaft.length(), n(-d.y(), d.x());
      path.moveTo(e.headTo);
      path.lineTo(e.headTo - d * 9 + n * 4);
      path.moveTo(e.headTo);
      path.lineTo(e.headTo - d * 9 - n * 4);
      path.moveTo(e.headFrom);
      path.lineTo(e.headTo);
    }
    auto* item = s->addPath(path, pen);
    item->setData(0, e.from);
    item->setData(1, e.to);
    item->setToolTip(e.label);
    auto* text = s->addSimpleText(pruned ? QStringLiteral("✗ ") + e.label : e.label);
    QFont f = text->font();
    f.setPointSizeF(8.5);
    f.setBold(pruned);
    text->setFont(f);
    text->setBrush(c.darker(120));
    text->setPos(e.labelAt - QPointF(text->boundingRect().width() / 2, text->boundingRect().height() / 2));
    text->setData(0, e.from);
    text->setData(1, e.to);
  }
  for (const auto& n : layout.nodes) {
    QPainterPath box;
    box.addRoundedRect(n.rect, 5, 5);
    s->addPath(box, QPen(n.color.darker(130), 1.2), n.color)->setZValue(2);
    auto* text = s->addSimpleText(n.label);
    QFont f = text->font();
    f.setPointSizeF(9);
    f.setBold(true);
    text->setFont(f);
    text->setBrush(n.color.lightness() > 150 ? Qt::black : Qt::white);
    text->setPos(n.rect.center() - QPointF(text->boundingRect().width() / 2, text->boundingRect().height() / 2));
    text->setZValue(3);
  }
  s->setSceneRect(layout.bounds.adjusted(-10, -10, 10, 10));
  fitInView(sceneRect(), Qt::KeepAspectRatio);
}

QImage SceneGraphView::toImage(double scale) const {
  const QRectF r = scene()->sceneRect();
  QImage image((r.size() * scale).toSize(), QImage::Format_ARGB32);
  image.fill(Qt::white);
  QPainter painter(&image);
  painter.setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
  scene()->render(&painter, QRectF(QPointF(0, 0), r.size() * scale), r);
  return image;
}

void SceneGraphView::mouseMoveEvent(QMouseEvent* event) {
  QGraphicsItem* item = itemAt(event->position().toPoint());
  if (item && item->data(0).isValid()) emit edgeHovered(item->data(0).toInt(), item->data(1).toInt());
  else emit edgeHovered(-1, -1);
  QGraphicsView::mouseMoveEvent(event);
}

void SceneGraphView::resizeEvent(QResizeEvent* event) {
  QGraphicsView::resizeEvent(event);
  fitInView(sceneRect(), Qt::KeepAspectRatio);
}

}  // namespace ogsgg
