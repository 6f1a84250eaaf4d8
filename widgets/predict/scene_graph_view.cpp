#include "widgets/predict/scene_graph_view.h"

#include <cmath>

#include <QGraphicsPathItem>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QFileInfo>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPathStroker>
#include <QBuffer>

#include "core/util/atomic_file.h"

namespace ogsgg {

SceneGraphView::SceneGraphView(QWidget* parent) : QGraphicsView(parent) {
  setScene(new QGraphicsScene(this));
  setRenderHints(QPainter::Antialiasing | QPainter::TextAntialiasing);
  setMouseTracking(true);
  setBackgroundBrush(Qt::white);
}

namespace {

QColor qcolor(Rgb c) { return QColor(c.r, c.g, c.b); }
QPointF qpoint(Point p) { return QPointF(p.x, p.y); }
QString qs(const std::string& s) { return QString::fromStdString(s); }

}  // namespace

void SceneGraphView::setGraph(const SceneGraphLayout& layout) {
  m_layout = layout;
  QGraphicsScene* s = scene();
  s->clear();
  for (const auto& e : layout.edges) {
    const bool pruned = e.kind == EdgeKind::Pruned;
    const QColor c = qcolor(edgeColor(e.kind));
    QPen pen(c, pruned ? 2.6 : 1.6);
    if (e.kind == EdgeKind::Implied) pen.setStyle(Qt::DashLine);
    if (pruned) pen.setStyle(Qt::DotLine);
    QPainterPath path;
    if (!e.spline.empty()) {
      path.moveTo(qpoint(e.spline[0]));
      for (size_t k = 1; k + 2 < e.spline.size(); k += 3) path.cubicTo(qpoint(e.spline[k]), qpoint(e.spline[k + 1]), qpoint(e.spline[k + 2]));
    }
    // Arrow head from the spline's end to Graphviz's arrow point.
    const QPointF headFrom = qpoint(e.headFrom), headTo = qpoint(e.headTo);
    const QLineF shaft(headFrom, headTo);
    if (shaft.length() > 0.5) {
      const QPointF d = (headTo - headFrom) / shaft.length(), n(-d.y(), d.x());
      path.moveTo(headTo);
      path.lineTo(headTo - d * 9 + n * 4);
      path.moveTo(headTo);
      path.lineTo(headTo - d * 9 - n * 4);
      path.moveTo(headFrom);
      path.lineTo(headTo);
    }
    auto* item = s->addPath(path, pen);
    item->setData(0, e.from);
    item->setData(1, e.to);
    item->setToolTip(qs(e.label));
    auto* text = s->addSimpleText(pruned ? QStringLiteral("✗ ") + qs(e.label) : qs(e.label));
    QFont f = text->font();
    f.setPointSizeF(8.5);
    f.setBold(pruned);
    text->setFont(f);
    text->setBrush(c.darker(120));
    text->setPos(qpoint(e.labelAt) - QPointF(text->boundingRect().width() / 2, text->boundingRect().height() / 2));
    text->setData(0, e.from);
    text->setData(1, e.to);
  }
  for (const auto& n : layout.nodes) {
    const QRectF rect(n.x, n.y, n.width, n.height);
    const QColor color = qcolor(n.color);
    QPainterPath box;
    box.addRoundedRect(rect, 5, 5);
    s->addPath(box, QPen(color.darker(130), 1.2), color)->setZValue(2);
    auto* text = s->addSimpleText(qs(n.label));
    QFont f = text->font();
    f.setPointSizeF(9);
    f.setBold(true);
    text->setFont(f);
    text->setBrush(n.color.lightness() > 150 ? Qt::black : Qt::white);
    text->setPos(rect.center() - QPointF(text->boundingRect().width() / 2, text->boundingRect().height() / 2));
    text->setZValue(3);
  }
  s->setSceneRect(QRectF(0, 0, layout.width, layout.height).adjusted(-10, -10, 10, 10));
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

bool SceneGraphView::save(const QString& path, QString* error) const {
  const QString ext = QFileInfo(path).suffix().toLower();
  if (ext == QStringLiteral("dot") || ext == QStringLiteral("svg")) {
    if (auto s = writeFileAtomic(path.toStdString(), ext == QStringLiteral("dot") ? m_layout.dot : m_layout.svg); !s) {
      if (error) *error = QString::fromStdString(s.error().what());
      return false;
    }
    return true;
  }
  if (ext == QStringLiteral("png")) {
    QByteArray png;
    QBuffer buffer(&png);
    if (!buffer.open(QIODevice::WriteOnly) || !toImage().save(&buffer, "PNG")) {
      if (error) *error = tr("%1: the PNG could not be made").arg(path);
      return false;
    }
    if (auto s = writeFileAtomic(path.toStdString(), std::string_view(png.constData(), static_cast<size_t>(png.size()))); !s) {
      if (error) *error = QString::fromStdString(s.error().what());
      return false;
    }
    return true;
  }
  if (error) *error = tr("%1: export as .dot, .svg or .png").arg(path);
  return false;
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
