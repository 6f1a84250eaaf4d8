#include "widgets/annotate/annotation_canvas.h"

#include <algorithm>
#include <cmath>

#include <QGraphicsLineItem>
#include <QGraphicsPathItem>
#include <QGraphicsPixmapItem>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainterPath>
#include <QScrollBar>
#include <QWheelEvent>

#include "core/inspect/palette.h"
#include "widgets/annotate/annotation_document.h"

namespace ogsgg {
namespace {

constexpr double kHandle = 7.0;  // corner handle size, in view pixels
constexpr int kLabelledProposals = 20;  // proposals drawn with their class and confidence (and the current one)

// A label of constant screen size (it ignores the zoom), its top left at an image point.
QGraphicsRectItem* label(QGraphicsScene* scene, const QString& text, const QColor& color, const QPointF& at) {
  auto* bg = scene->addRect(QRectF(), Qt::NoPen, QColor(color.red(), color.green(), color.blue(), 215));
  auto* t = new QGraphicsSimpleTextItem(text, bg);
  QFont f = t->font();
  f.setPointSizeF(9);
  f.setBold(true);
  t->setFont(f);
  t->setBrush(color.lightness() > 150 ? Qt::black : Qt::white);
  const QRectF r = t->boundingRect().adjusted(-3, -1, 3, 1);
  bg->setRect(r);
  bg->setFlag(QGraphicsItem::ItemIgnoresTransformations);
  bg->setPos(at);
  bg->setZValue(5);
  return bg;
}

QPen cosmetic(const QColor& color, double width, Qt::PenStyle style = Qt::SolidLine) {
  QPen pen(color, width, style);
  pen.setCosmetic(true);  // in view pixels at any zoom: nothing to redraw on a wheel step
  return pen;
}

// An arrow's head in view pixels (it ignores the zoom), its tip at the line's end, pointing along the line.
QGraphicsPathItem* arrowHead(QGraphicsScene* scene, const QPen& pen, const QLineF& line) {
  QPainterPath head;
  head.moveTo(-10, -5);
  head.lineTo(0, 0);
  head.lineTo(-10, 5);
  QGraphicsPathItem* item = scene->addPath(head, pen);
  item->setFlag(QGraphicsItem::ItemIgnoresTransformations);
  item->setPos(line.p2());
  item->setRotation(-line.angle());
  return item;
}

// Where an arrow from box s to box o runs: centre to centre, except between nested boxes (a cup on a
// table), where that line would stay inside the outer box: then from the inner box's centre to the outer
// box's nearest edge, so the arrow and its label stand out of the inner box.
QLineF arrowLine(const QRectF& s, const QRectF& o) {
  QPointF a = s.center(), b = o.center();
  auto nearestEdge = [](const QRectF& r, const QPointF& p) {
    const double left = p.x() - r.left(), right = r.right() - p.x(), top = p.y() - r.top(), bottom = r.bottom() - p.y();
    const double m = std::min({left, right, top, bottom});
    if (m == top) return QPointF(p.x(), r.top());
    if (m == bottom) return QPointF(p.x(), r.bottom());
    if (m == left) return QPointF(r.left(), p.y());
    return QPointF(r.right(), p.y());
  };
  const double as = s.width() * s.height(), ao = o.width() * o.height();
  if (o.contains(a) && ao > as) b = nearestEdge(o, a);
  else if (s.contains(b) && as > ao) a = nearestEdge(s, b);
  return {a, b};
}

}  // namespace

QColor boxColor(int object) {
  const Rgb c = objectColor(object);
  return QColor(c.r, c.g, c.b);
}

AnnotationCanvas::AnnotationCanvas(QWidget* parent) : QGraphicsView(parent) {
  setScene(new QGraphicsScene(this));
  setRenderHints(QPainter::Antialiasing | QPainter::SmoothPixmapTransform);
  setTransformationAnchor(QGraphicsView::NoAnchor);  // wheelEvent keeps the point under the cursor itself
  setResizeAnchor(QGraphicsView::AnchorViewCenter);
  setBackgroundBrush(QColor(60, 60, 64));
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);  // the middle button pans, F fits
  setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  setObjectName(QStringLiteral("annotationCanvas"));
}

void AnnotationCanvas::setDocument(AnnotationDocument* document) {
  m_document = document;
  connect(document, &AnnotationDocument::imageEdited, this, [this](int i) {
    if (i == m_image) rebuild();
  });
  connect(document, &AnnotationDocument::reset, this, [this] { setImage(m_document->imageCount() ? 0 : -1); });
}

void AnnotationCanvas::setImage(int image) {
  m_image = image;
  // The photo is read once per image and stays one item; edits redraw the boxes and arrows over it,
  // selection and zoom change no item but the ones that show them.
  QPixmap photo;
  if (m_document && image >= 0 && image < m_document->imageCount()) {
    const QString file = m_document->imageFile(image);
    photo = QPixmap(file);
    if (photo.isNull()) {
      const SceneGraph& g = m_document->image(image);
      photo = QPixmap(std::max(1, g.width), std::max(1, g.height));
      photo.fill(QColor(90, 90, 96));
      const QString id = QString::fromStdString(g.id);
      m_missingText = file.isEmpty() ? tr("No image file for \"%1\" in %2\n(looked for %1.png, .jpg, .jpeg, .bmp, .tif)").arg(id, m_document->imagesDir())
                                     : tr("%1 cannot be read as an image").arg(file);
    } else {
      m_missingText.clear();
    }
  }
  delete m_missing;
  m_missing = nullptr;
  if (!m_missingText.isEmpty()) {
    m_missing = scene()->addSimpleText(m_missingText);
    QFont f = m_missing->font();
    f.setPointSizeF(11);
    m_missing->setFont(f);
    m_missing->setBrush(QColor(255, 225, 140));
    m_missing->setFlag(QGraphicsItem::ItemIgnoresTransformations);
    m_missing->setPos(8, 8);
    m_missing->setZValue(20);
  }
  if (!m_photoItem) {
    m_photoItem = scene()->addPixmap(photo);
    m_photoItem->setZValue(0);
    // Kept scaled at the view's resolution: a repaint (a drag, hundreds of proposals drawn) blits it instead of rescaling the photo.
    m_photoItem->setCacheMode(QGraphicsItem::DeviceCoordinateCache);
  } else {
    m_photoItem->setPixmap(photo);
  }
  m_imageSize = photo.size();
  // Room around the image to scroll into, so a zoom about a point near its edge can keep that point under the cursor.
  const double margin = std::max(m_imageSize.width(), m_imageSize.height());
  scene()->setSceneRect(QRectF(QPointF(0, 0), m_imageSize).adjusted(-margin, -margin, margin, margin));
  m_selected = -1;
  m_subject = -1;
  m_lastClick = {-1000, -1000};
  m_highlighted.clear();
  setPendingBox({});
  rebuild();
  fit();
}

void AnnotationCanvas::setMode(Mode mode) {
  m_mode = mode;
  m_subject = -1;
  setCursor(mode == Mode::Select ? Qt::ArrowCursor : Qt::CrossCursor);
  restyle();
  emit modeChanged(mode);
}

void AnnotationCanvas::setShowImplied(bool show) {
  m_showImplied = show;
  rebuild();
}

void AnnotationCanvas::selectObject(int object) {
  m_selected = object;
  restyle();
  emit objectSelected(object);
}

void AnnotationCanvas::highlight(const std::vector<int>& objects) {
  m_highlighted = std::set<int>(objects.begin(), objects.end());
  restyle();
}

void AnnotationCanvas::fit() {
  m_userZoom = false;
  if (m_imageSize.isEmpty()) return;
  fitInView(QRectF(QPointF(0, 0), m_imageSize), Qt::KeepAspectRatio);
  layoutLabels();
}

QPoint AnnotationCanvas::viewportPoint(const QPointF& imagePoint) const { return mapFromScene(imagePoint); }

QRectF AnnotationCanvas::boxRect(int object) const {
  const ogsgg::Box& b = m_document->image(m_image).objects.at(static_cast<size_t>(object)).box;
  return {b.x, b.y, b.w, b.h};
}

void AnnotationCanvas::clearDrawing() {
  for (ObjectItems& o : m_objects) {
    delete o.box;  // (its label and handles are separate top-level items)
    delete o.label;
    for (QGraphicsRectItem* h : o.handles) delete h;
  }
  m_objects.clear();
  for (ArrowItems& a : m_arrows) {
    delete a.line;
    delete a.head;
    delete a.label;
  }
  m_arrows.clear();
  m_labels.clear();
  delete m_rubber;
  delete m_dragged;
  m_rubber = nullptr;
  m_dragged = nullptr;
}

void AnnotationCanvas::rebuild() {
  ++m_rebuilds;
  clearDrawing();
  if (!m_document || m_image < 0 || m_image >= m_document->imageCount()) return;
  QGraphicsScene* s = scene();
  const SceneGraph& g = m_document->image(m_image);
  for (size_t i = 0; i < g.objects.size(); ++i) {
    const int obj = static_cast<int>(i);
    const QColor c = boxColor(obj);
    ObjectItems items;
    items.box = s->addRect(boxRect(obj));
    items.box->setZValue(1);
    items.box->setData(0, obj);
    items.box->setToolTip(m_document->objectName(m_image, obj));
    items.label = label(s, m_document->objectName(m_image, obj), c, boxRect(obj).topLeft());
    addLabel(items.label, boxRect(obj).topLeft(), 1);
    const QRectF r = boxRect(obj);
    const QPointF corners[] = {r.topLeft(), r.topRight(), r.bottomRight(), r.bottomLeft()};
    for (int k = 0; k < 4; ++k) {
      auto* h = s->addRect(QRectF(-kHandle / 2, -kHandle / 2, kHandle, kHandle), cosmetic(Qt::white, 1), c);
      h->setFlag(QGraphicsItem::ItemIgnoresTransformations);
      h->setPos(corners[k]);
      h->setZValue(6);
      items.handles[static_cast<size_t>(k)] = h;
    }
    m_objects.push_back(items);
  }
  auto arrow = [&](int from, int to, const QString& text, bool dashed, const QString& rule = {}) {
    const QLineF line = arrowLine(boxRect(from), boxRect(to));
    const QPointF a = line.p1(), b = line.p2();
    if (line.length() < 1) return;
    const QColor c = boxColor(from);
    ArrowItems items{from, to, dashed, nullptr, nullptr, nullptr};
    items.line = s->addLine(line, cosmetic(c, 2.0, dashed ? Qt::DashLine : Qt::SolidLine));
    items.line->setZValue(3);
    items.line->setToolTip(m_document->objectName(m_image, from) + QLatin1Char(' ') + text + QLatin1Char(' ') + m_document->objectName(m_image, to) +
                           (rule.isEmpty() ? QString() : tr(" (implied: %1)").arg(rule)));
    items.head = arrowHead(s, cosmetic(c, 2.0), line);
    items.head->setZValue(3);
    items.label = label(s, text, dashed ? QColor(230, 230, 230) : QColor(255, 255, 255), (a + b) / 2);
    if (auto* t = dynamic_cast<QGraphicsSimpleTextItem*>(items.label->childItems().value(0))) t->setBrush(QColor(20, 20, 20));
    addLabel(items.label, (a + b) / 2, 2);
    m_arrows.push_back(items);
  };
  for (const Triplet& t : g.triplets)
    if (t.s >= 0 && t.o >= 0 && t.s < static_cast<int>(g.objects.size()) && t.o < static_cast<int>(g.objects.size()))
      arrow(t.s, t.o, m_document->predicateName(t.p), false);
  if (m_showImplied)
    for (const Implication& imp : m_document->implied(m_image))
      arrow(imp.triplet.s, imp.triplet.o, m_document->predicateName(imp.triplet.p), true, QString::fromStdString(imp.rule));
  m_denseArrows = g.triplets.size() > 10;
  applyStyles();
  drawReview();  // (it lays the labels out, the review's with them)
}

void AnnotationCanvas::setReview(const CanvasReview& review) {
  m_review = review;
  drawReview();
}

void AnnotationCanvas::setComparison(const CanvasComparison& comparison) {
  m_comparison = comparison;
  drawReview();
}

void AnnotationCanvas::drawComparison() {
  if (m_comparison.image != m_image) return;
  QGraphicsScene* s = scene();
  const QColor theirs(0, 150, 160), mine(214, 39, 40);
  const int n = static_cast<int>(m_document->image(m_image).objects.size());
  for (const CanvasComparison::TheirBox& b : m_comparison.theirs) {
    auto* box = s->addRect(QRectF(b.box.x, b.box.y, b.box.w, b.box.h), cosmetic(theirs, b.current ? 3.5 : 1.8, Qt::DashLine),
                           b.current ? QBrush(QColor(0, 150, 160, 45)) : QBrush(Qt::NoBrush));
    box->setZValue(b.current ? 7.5 : 7);
    box->setToolTip(tr("Theirs: %1 (M: mine, T: theirs, B: both, N: neither)").arg(QString::fromStdString(b.label)));
    m_reviewItems.push_back(box);
    QGraphicsRectItem* text = label(s, QString::fromStdString(b.label), theirs, QPointF(b.box.x, b.box.y + b.box.h));
    text->setZValue(b.current ? 9 : 8);
    m_reviewItems.push_back(text);
    m_reviewLabels.push_back({text, QPointF(b.box.x, b.box.y + b.box.h), b.current ? 0 : 3});
  }
  for (int o : m_comparison.mineOnly) {
    if (o < 0 || o >= n) continue;
    auto* frame = s->addRect(boxRect(o).adjusted(-3, -3, 3, 3), cosmetic(mine, 2.5, Qt::DashLine));
    frame->setZValue(7.4);
    frame->setToolTip(tr("Only mine: %1").arg(m_document->objectName(m_image, o)));
    m_reviewItems.push_back(frame);
  }
  for (const CanvasComparison::Edge& e : m_comparison.edges) {
    if (e.triplet.s < 0 || e.triplet.o < 0 || e.triplet.s >= n || e.triplet.o >= n) continue;
    const QLineF line = arrowLine(boxRect(e.triplet.s), boxRect(e.triplet.o));
    if (line.length() < 1) continue;
    auto* item = s->addLine(line, cosmetic(theirs, e.current ? 3.5 : 1.8, Qt::DashDotLine));
    item->setZValue(e.current ? 7.5 : 7);
    item->setToolTip(QString::fromStdString(e.label));
    QGraphicsPathItem* tip = arrowHead(s, cosmetic(theirs, e.current ? 3.5 : 1.8), line);
    tip->setZValue(item->zValue());
    m_reviewItems.push_back(item);
    m_reviewItems.push_back(tip);
    QGraphicsRectItem* l = label(s, QString::fromStdString(e.label), theirs, line.center() + QPointF(0, 8));
    l->setZValue(e.current ? 9 : 8);
    m_reviewItems.push_back(l);
    m_reviewLabels.push_back({l, line.center() + QPointF(0, 8), e.current ? 0 : 3});
  }
}

void AnnotationCanvas::drawReview() {
  for (QGraphicsItem* item : m_reviewItems) delete item;
  m_reviewItems.clear();
  m_reviewLabels.clear();
  if (!m_document || m_image < 0 || m_image >= m_document->imageCount()) return layoutLabels();
  QGraphicsScene* s = scene();
  const QColor proposal(255, 170, 0), suggestion(170, 80, 255);
  int flat = 0;
  for (const Proposal& p : m_review.proposals) {
    const bool current = flat++ == m_review.current;
    auto* box = s->addRect(QRectF(p.box.x, p.box.y, p.box.w, p.box.h), cosmetic(proposal, current ? 3.5 : 1.5, Qt::DashLine),
                           current ? QBrush(QColor(255, 170, 0, 45)) : QBrush(Qt::NoBrush));
    box->setZValue(current ? 7.5 : 7);
    const QString name = p.className.empty() ? QString::fromStdString(p.detectorLabel) + tr(" (no class)") : QString::fromStdString(p.className);
    box->setToolTip(tr("Proposal: %1, confidence %2 (Enter accepts, X rejects, Tab: next)").arg(name).arg(static_cast<double>(p.confidence), 0, 'f', 2));
    m_reviewItems.push_back(box);
    if (current || flat <= kLabelledProposals) {  // a detector may propose hundreds: the best ones are labelled
      QGraphicsRectItem* text = label(s, QStringLiteral("%1? %2").arg(name).arg(static_cast<double>(p.confidence), 0, 'f', 2),
                                      current ? proposal : proposal.lighter(130), QPointF(p.box.x, p.box.y + p.box.h));
      text->setZValue(current ? 9 : 8);
      m_reviewItems.push_back(text);
      m_reviewLabels.push_back({text, QPointF(p.box.x, p.box.y + p.box.h), current ? 0 : 3});
    }
  }
  const int n = static_cast<int>(m_document->image(m_image).objects.size());
  for (const CanvasReview::Edge& e : m_review.suggestions) {
    const bool current = flat++ == m_review.current;
    if (e.triplet.s < 0 || e.triplet.o < 0 || e.triplet.s >= n || e.triplet.o >= n) continue;
    const QLineF line = arrowLine(boxRect(e.triplet.s), boxRect(e.triplet.o));
    if (line.length() < 1) continue;
    QColor c = suggestion;
    c.setAlpha(current ? 255 : 110);
    auto* item = s->addLine(line, cosmetic(c, current ? 3.5 : 1.5, current ? Qt::SolidLine : Qt::DashDotLine));
    item->setZValue(current ? 7.5 : 7);
    const QString text = QString::fromStdString(e.predicate) + QLatin1Char('?');
    item->setToolTip(tr("Suggested: %1 %2 %3 (Enter accepts, X rejects, Tab: next)")
                         .arg(m_document->objectName(m_image, e.triplet.s), QString::fromStdString(e.predicate), m_document->objectName(m_image, e.triplet.o)));
    QGraphicsPathItem* tip = arrowHead(s, cosmetic(c, current ? 3.5 : 1.5), line);
    tip->setZValue(current ? 7.5 : 7);
    m_reviewItems.push_back(item);
    m_reviewItems.push_back(tip);
    if (current) {
      // The suggestion under review: its two boxes outlined in its colour, subject solid, object dashed.
      for (int k : {0, 1}) {
        auto* frame = s->addRect(boxRect(k == 0 ? e.triplet.s : e.triplet.o).adjusted(-2, -2, 2, 2), cosmetic(suggestion, 4.0, k == 0 ? Qt::SolidLine : Qt::DashLine));
        frame->setZValue(7.4);
        m_reviewItems.push_back(frame);
      }
    }
    if (current || m_review.suggestions.size() <= 12) {
      QGraphicsRectItem* l = label(s, text, c, line.center() + QPointF(0, 8));
      l->setZValue(current ? 9 : 8);
      m_reviewItems.push_back(l);
      m_reviewLabels.push_back({l, line.center() + QPointF(0, 8), current ? 0 : 3});
    }
  }
  drawComparison();
  layoutLabels();
}

void AnnotationCanvas::addLabel(QGraphicsRectItem* item, const QPointF& anchor, int priority) { m_labels.push_back({item, anchor, priority}); }

void AnnotationCanvas::layoutLabels() {
  std::vector<const PlacedLabel*> order;
  for (const auto* list : {&m_labels, &m_reviewLabels})
    for (const PlacedLabel& l : *list)
      if (l.item->isVisible()) order.push_back(&l);
  std::stable_sort(order.begin(), order.end(), [](const PlacedLabel* a, const PlacedLabel* b) { return a->priority < b->priority; });
  const QTransform toView = viewportTransform(), toScene = toView.inverted();
  std::vector<QRectF> placed;
  placed.reserve(order.size());
  for (const PlacedLabel* l : order) {
    const QRectF local = l->item->rect();  // view pixels: the label ignores the zoom
    const QPointF at = toView.map(l->anchor);
    // Down, then up, one label height at a time, then to the right: the first place that covers no label placed before.
    QPointF best = at;
    bool found = false;
    for (int step = 0; step < 12 && !found; ++step) {
      const double dy = (step % 2 ? 1 : -1) * ((step + 1) / 2) * (local.height() + 1);
      const double dx = step >= 8 ? (step - 7) * 40.0 : 0.0;
      const QPointF p = at + QPointF(dx, step == 0 ? 0 : dy);
      const QRectF r = local.translated(p);
      if (std::none_of(placed.begin(), placed.end(), [&](const QRectF& q) { return q.intersects(r); })) {
        best = p;
        found = true;
      }
    }
    placed.push_back(local.translated(best));
    l->item->setPos(toScene.map(best));
  }
}

std::vector<QRectF> AnnotationCanvas::labelRects() const {
  std::vector<QRectF> out;
  const QTransform toView = viewportTransform();
  for (const auto* list : {&m_labels, &m_reviewLabels})
    for (const PlacedLabel& l : *list)
      if (l.item->isVisible()) out.push_back(l.item->rect().translated(toView.map(l.item->pos())));
  return out;
}

void AnnotationCanvas::setPendingBox(const QRectF& box) {
  delete m_pending;
  m_pending = nullptr;
  if (box.isEmpty()) return;
  m_pending = scene()->addRect(box, cosmetic(Qt::yellow, 2.0, Qt::DashLine), QColor(255, 255, 0, 35));
  m_pending->setZValue(10);
}

void AnnotationCanvas::restyle() {
  applyStyles();
  layoutLabels();
}

void AnnotationCanvas::applyStyles() {
  for (size_t i = 0; i < m_objects.size(); ++i) {
    const int obj = static_cast<int>(i);
    const QColor c = boxColor(obj);
    const bool strong = obj == m_selected || obj == m_subject || m_highlighted.count(obj);
    m_objects[i].box->setPen(cosmetic(c, strong ? 3.5 : 2.0));
    m_objects[i].box->setBrush(QColor(c.red(), c.green(), c.blue(), strong ? 60 : 25));
    for (QGraphicsRectItem* h : m_objects[i].handles) h->setVisible(obj == m_selected);
  }
  // Labels of every arrow on sparse images; on dense ones, those of the selected or highlighted objects.
  const bool focus = m_selected >= 0 || !m_highlighted.empty();
  for (ArrowItems& a : m_arrows) {
    const bool labelled = !m_denseArrows ? true
                          : focus ? (a.from == m_selected || a.to == m_selected || (m_highlighted.count(a.from) && m_highlighted.count(a.to)))
                                  : false;
    a.label->setVisible(labelled);
  }
}

std::vector<int> AnnotationCanvas::objectsAt(const QPointF& p) const {
  std::vector<int> out;
  if (!m_document || m_image < 0) return out;
  const SceneGraph& g = m_document->image(m_image);
  for (size_t i = 0; i < g.objects.size(); ++i)
    if (boxRect(static_cast<int>(i)).contains(p)) out.push_back(static_cast<int>(i));
  auto area = [this](int o) { return boxRect(o).width() * boxRect(o).height(); };
  std::stable_sort(out.begin(), out.end(), [&](int a, int b) { return area(a) < area(b); });
  return out;
}

int AnnotationCanvas::objectAt(const QPointF& p) const {
  // The smallest box under the point, so nested objects stay reachable.
  const std::vector<int> hits = objectsAt(p);
  return hits.empty() ? -1 : hits.front();
}

int AnnotationCanvas::cornerAt(const QPointF& p) const {
  if (m_selected < 0) return -1;
  const QRectF r = boxRect(m_selected);
  const double tol = kHandle / std::max(1e-6, transform().m11());
  const QPointF corners[] = {r.topLeft(), r.topRight(), r.bottomRight(), r.bottomLeft()};
  for (int c = 0; c < 4; ++c)
    if (std::abs(p.x() - corners[c].x()) <= tol && std::abs(p.y() - corners[c].y()) <= tol) return c;
  return -1;
}

ogsgg::Box AnnotationCanvas::clampedBox(const QRectF& in) const {
  // Each corner to its nearest pixel (not the width on its own): the box's edges are where its corners were.
  const QRectF r = in.normalized().intersected(QRectF(QPointF(0, 0), m_imageSize));
  const double left = std::round(r.left()), top = std::round(r.top());
  return {left, top, std::round(r.right()) - left, std::round(r.bottom()) - top};
}

void AnnotationCanvas::mousePressEvent(QMouseEvent* event) {
  m_pressScene = mapToScene(event->position().toPoint());
  m_pressView = event->position().toPoint();
  if (event->button() == Qt::MiddleButton) {
    m_drag = Drag::Pan;
    return;
  }
  if (event->button() != Qt::LeftButton || !m_document || m_image < 0) return;
  if (m_mode == Mode::Box) {
    m_drag = Drag::NewBox;
    m_rubber = scene()->addRect(QRectF(m_pressScene, QSizeF(0, 0)), cosmetic(Qt::yellow, 2.0, Qt::DashLine));
    m_rubber->setZValue(10);
    return;
  }
  // A click on the spot of the last click (no drag between) takes the next box under the cursor.
  const std::vector<int> hits = objectsAt(m_pressScene);
  const bool again = (m_pressView - m_lastClick).manhattanLength() <= 3;
  m_pressMoved = false;
  auto after = [&hits](int current) {
    const auto it = std::find(hits.begin(), hits.end(), current);
    return it == hits.end() ? hits.front() : *(it + 1 == hits.end() ? hits.begin() : it + 1);
  };
  if (m_mode == Mode::Relation) {
    if (hits.empty()) return;
    if (m_subject < 0 || (again && std::count(hits.begin(), hits.end(), m_subject))) {
      m_subject = m_subject < 0 ? hits.front() : after(m_subject);
      m_lastClick = m_pressView;
      restyle();
      return;
    }
    // The object: the smallest box here that is not the subject (clicking inside the subject's box reaches the box under it).
    const auto object = std::find_if(hits.begin(), hits.end(), [this](int o) { return o != m_subject; });
    if (object == hits.end()) return;
    m_lastClick = {-1000, -1000};
    const int subject = m_subject;
    m_subject = -1;
    restyle();
    emit relationRequested(subject, *object, m_pressView);
    return;
  }
  m_corner = again ? -1 : cornerAt(m_pressScene);
  if (m_corner >= 0) {
    m_drag = Drag::Resize;
    m_startRect = boxRect(m_selected);
    return;
  }
  const int hit = hits.empty() ? -1 : again ? after(m_selected) : hits.front();
  if (hit != m_selected) selectObject(hit);
  if (hit >= 0) {
    m_drag = Drag::Move;
    m_startRect = boxRect(hit);
  }
}

void AnnotationCanvas::pickForRelation(int object) {
  if (!m_document || m_image < 0 || object < 0 || object >= static_cast<int>(m_document->image(m_image).objects.size())) return;
  if (m_subject < 0) {
    m_subject = object;
    restyle();
    return;
  }
  if (object == m_subject) return;
  const int subject = m_subject;
  m_subject = -1;
  restyle();
  emit relationRequested(subject, object, viewportPoint(boxRect(object).topLeft()));
}

void AnnotationCanvas::mouseMoveEvent(QMouseEvent* event) {
  const QPointF p = mapToScene(event->position().toPoint());
  if (m_drag != Drag::None && (event->position().toPoint() - m_pressView).manhattanLength() > 3) m_pressMoved = true;
  switch (m_drag) {
    case Drag::Pan: {
      const QPoint d = event->position().toPoint() - m_pressView;
      horizontalScrollBar()->setValue(horizontalScrollBar()->value() - d.x());
      verticalScrollBar()->setValue(verticalScrollBar()->value() - d.y());
      m_pressView = event->position().toPoint();
      return;
    }
    case Drag::NewBox:
      if (m_rubber) m_rubber->setRect(QRectF(m_pressScene, p).normalized());
      return;
    case Drag::Move:
    case Drag::Resize: {
      QRectF r = m_startRect;
      if (m_drag == Drag::Move) r.translate(p - m_pressScene);
      else {
        if (m_corner == 0 || m_corner == 3) r.setLeft(p.x());
        if (m_corner == 1 || m_corner == 2) r.setRight(p.x());
        if (m_corner == 0 || m_corner == 1) r.setTop(p.y());
        if (m_corner == 2 || m_corner == 3) r.setBottom(p.y());
      }
      if (!m_dragged) m_dragged = scene()->addRect(r, cosmetic(Qt::white, 1.5, Qt::DashLine));
      m_dragged->setRect(r.normalized());
      m_dragged->setZValue(10);
      return;
    }
    case Drag::None: {
      const int hit = objectAt(p);
      viewport()->setCursor(m_mode != Mode::Select ? Qt::CrossCursor
                            : cornerAt(p) >= 0  ? Qt::SizeFDiagCursor
                            : hit >= 0          ? Qt::SizeAllCursor
                                                : Qt::ArrowCursor);
      return;
    }
  }
}

void AnnotationCanvas::mouseReleaseEvent(QMouseEvent* event) {
  const Drag drag = m_drag;
  m_drag = Drag::None;
  if (m_mode == Mode::Select && event->button() == Qt::LeftButton) m_lastClick = m_pressMoved ? QPoint(-1000, -1000) : m_pressView;
  const QPointF p = mapToScene(event->position().toPoint());
  if (drag == Drag::NewBox) {
    const QRectF r = QRectF(m_pressScene, p).normalized();
    if (m_rubber) {
      scene()->removeItem(m_rubber);
      delete m_rubber;
      m_rubber = nullptr;
    }
    // A drag of 4 screen pixels or more each way is a box (less is a click that slipped): at a high zoom, boxes
    // of a few image pixels can be drawn.
    const QPoint moved = event->position().toPoint() - m_pressView;
    const ogsgg::Box b = clampedBox(r);
    if (std::abs(moved.x()) >= 4 && std::abs(moved.y()) >= 4 && b.w >= 1 && b.h >= 1) emit boxDrawn(QRectF(b.x, b.y, b.w, b.h), event->position().toPoint());
    return;
  }
  if ((drag == Drag::Move || drag == Drag::Resize) && m_dragged && m_selected >= 0) {
    const ogsgg::Box b = clampedBox(m_dragged->rect());
    delete m_dragged;
    m_dragged = nullptr;
    if (b.w >= 2 && b.h >= 2 && m_pressMoved) m_document->setBox(m_image, m_selected, b);
  }
}

void AnnotationCanvas::wheelEvent(QWheelEvent* event) {
  // The image point under the cursor stays under it. (QGraphicsView's AnchorUnderMouse reads the last mouse
  // move the view saw, which our own mouseMoveEvent keeps from it: the zoom drifted to the top left.)
  const QPointF cursor = event->position();
  const QPointF fixed = viewportTransform().inverted().map(cursor);
  const double factor = std::pow(1.0015, event->angleDelta().y());
  scale(factor, factor);  // pens are cosmetic and labels and handles ignore the zoom: nothing to redraw
  const QPointF now = viewportTransform().map(fixed);
  horizontalScrollBar()->setValue(horizontalScrollBar()->value() + static_cast<int>(std::lround(now.x() - cursor.x())));
  verticalScrollBar()->setValue(verticalScrollBar()->value() + static_cast<int>(std::lround(now.y() - cursor.y())));
  m_userZoom = true;
  layoutLabels();
  event->accept();
}

void AnnotationCanvas::keyPressEvent(QKeyEvent* event) {
  if (m_selected >= 0 && m_document && m_mode == Mode::Select) {
    const double step = event->modifiers() & Qt::ShiftModifier ? 10 : 1;
    QPointF d;
    switch (event->key()) {
      case Qt::Key_Left: d = {-step, 0}; break;
      case Qt::Key_Right: d = {step, 0}; break;
      case Qt::Key_Up: d = {0, -step}; break;
      case Qt::Key_Down: d = {0, step}; break;
      case Qt::Key_Delete:
      case Qt::Key_Backspace: emit deleteRequested(m_selected); return;
      default: break;
    }
    if (!d.isNull()) {
      m_document->setBox(m_image, m_selected, clampedBox(boxRect(m_selected).translated(d)), true);
      return;
    }
  }
  QGraphicsView::keyPressEvent(event);
}

void AnnotationCanvas::resizeEvent(QResizeEvent* event) {
  QGraphicsView::resizeEvent(event);
  if (!m_userZoom) fit();  // a zoom the user chose survives a resize (F fits again)
  else layoutLabels();
}

}  // namespace ogsgg
