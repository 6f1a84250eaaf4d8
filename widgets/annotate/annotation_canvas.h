#pragma once
// The image canvas: the photo, one coloured box per object ("chair 2"), one labelled arrow per
// triplet (implied ones dashed when shown). Modes: select (move, resize by the corner handles, nudge
// with the arrow keys, delete), box (drag a new box; W) and relation (click subject then object; R).
// Clicking again on the same spot picks the next box under the cursor (smallest first), so a box covered
// by smaller ones, or one of two identical boxes, is reachable. Labels are laid out so they do not cover
// each other. Wheel zooms about the cursor (the point under it stays put), the middle button pans, F fits.

#include <array>
#include <set>
#include <vector>

#include <QGraphicsView>

#include "core/scene/scene_graph.h"
#include "widgets/annotate/image_assist.h"

class QGraphicsLineItem;
class QGraphicsPathItem;
class QGraphicsPixmapItem;
class QGraphicsRectItem;
class QGraphicsSimpleTextItem;

namespace ogsgg {

class AnnotationDocument;

/** Object i's box colour (core/inspect/palette.h: the same as its node in scene graph drawings). */
QColor boxColor(int object);

class AnnotationCanvas : public QGraphicsView {
  Q_OBJECT
 public:
  enum class Mode { Select, Box, Relation };
  explicit AnnotationCanvas(QWidget* parent = nullptr);

  void setDocument(AnnotationDocument* document);
  void setImage(int image);
  int image() const { return m_image; }
  void setMode(Mode mode);
  Mode mode() const { return m_mode; }
  void setShowImplied(bool show);
  int selectedObject() const { return m_selected; }
  void selectObject(int object);
  /** Objects drawn emphasised (a violation's or a triplet's), without changing the selection. */
  void highlight(const std::vector<int>& objects);
  const std::set<int>& highlighted() const { return m_highlighted; }
  void fit();
  /** Where an image pixel is in viewport coordinates (for tests and tooltips). */
  QPoint viewportPoint(const QPointF& imagePoint) const;
  /** Redraws the boxes and arrows from the document (edits); the photo item stays. */
  void rebuild();
  /** Proposals and suggestions under review, drawn over the annotation (dashed, "?" labels); the current one stands out. */
  void setReview(const CanvasReview& review);
  const CanvasReview& review() const { return m_review; }
  /** A second annotation's differences, drawn over the annotation in their own colour (dashed: theirs; red frames:
      mine only). */
  void setComparison(const CanvasComparison& comparison);
  const CanvasComparison& comparison() const { return m_comparison; }
  /** How many times the drawing was rebuilt (tests: zoom and selection must not rebuild). */
  int rebuildCount() const { return m_rebuilds; }
  bool userZoomed() const { return m_userZoom; }
  /** A box drawn, not yet an object: shown while its class picker is open. An empty rect clears it. */
  void setPendingBox(const QRectF& box);
  /** The objects under an image point, smallest first (ties: the earlier object), as clicks cycle through them. */
  std::vector<int> objectsAt(const QPointF& imagePoint) const;
  /** Relation mode: the subject picked by the first click, or −1. */
  int pendingSubject() const { return m_subject; }
  /** Relation mode: the same as clicking `object` (the object list does this). */
  void pickForRelation(int object);
  /** The text shown over the canvas when the image's file is missing (empty when it is there). */
  QString missingImageText() const { return m_missingText; }
  /** Every label's rectangle in viewport pixels, as drawn (tests: none covers another). */
  std::vector<QRectF> labelRects() const;

 signals:
  void boxDrawn(const QRectF& box, const QPoint& viewportAt);
  void relationRequested(int subject, int object, const QPoint& viewportAt);
  void objectSelected(int object);
  void modeChanged(Mode mode);
  void deleteRequested(int object);

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

 private:
  int objectAt(const QPointF& scenePoint) const;
  int cornerAt(const QPointF& scenePoint) const;  // 0..3 of the selected box, or −1
  QRectF boxRect(int object) const;
  ogsgg::Box clampedBox(const QRectF& r) const;
  /** Pens, brushes, handles and arrow labels for the selection, subject and highlight: no items made. */
  void restyle();
  /** restyle() without the label layout (rebuild() lays the labels out once, after the review is drawn). */
  void applyStyles();
  void clearDrawing();
  void drawReview();
  void drawComparison();  // part of drawReview: the same items and labels
  /** Moves the labels (constant screen size) so that none covers another: the current review item's first,
   *  then the objects', then the arrows'. Called after each drawing and zoom; it creates no item. */
  void layoutLabels();
  void addLabel(QGraphicsRectItem* item, const QPointF& anchor, int priority);

  struct ObjectItems {
    QGraphicsRectItem* box = nullptr;
    QGraphicsRectItem* label = nullptr;
    std::array<QGraphicsRectItem*, 4> handles{};
  };
  struct ArrowItems {
    int from, to;
    bool implied;
    QGraphicsLineItem* line;
    QGraphicsPathItem* head;
    QGraphicsRectItem* label;
  };

  AnnotationDocument* m_document = nullptr;
  int m_image = -1;
  Mode m_mode = Mode::Select;
  bool m_showImplied = false;
  int m_selected = -1;
  std::set<int> m_highlighted;
  int m_subject = -1;  // relation mode: the first click
  // A drag in progress.
  enum class Drag { None, NewBox, Move, Resize, Pan } m_drag = Drag::None;
  QPointF m_pressScene;
  QPoint m_pressView;
  QRectF m_startRect;
  int m_corner = -1;
  QGraphicsRectItem* m_rubber = nullptr;
  QGraphicsRectItem* m_dragged = nullptr;
  QSizeF m_imageSize;
  QGraphicsPixmapItem* m_photoItem = nullptr;  // the current image, or a grey stand-in when its file is missing
  std::vector<ObjectItems> m_objects;
  std::vector<ArrowItems> m_arrows;
  bool m_denseArrows = false;
  bool m_userZoom = false;
  int m_rebuilds = 0;
  CanvasReview m_review;
  CanvasComparison m_comparison;
  std::vector<QGraphicsItem*> m_reviewItems;
  struct PlacedLabel {
    QGraphicsRectItem* item;
    QPointF anchor;  // image point of its top left when nothing is in the way
    int priority;    // lower: placed first
  };
  std::vector<PlacedLabel> m_labels, m_reviewLabels;
  QGraphicsRectItem* m_pending = nullptr;
  QGraphicsSimpleTextItem* m_missing = nullptr;
  QString m_missingText;
  QPoint m_lastClick{-1000, -1000};  // where the last click without a drag was, for cycling
  bool m_pressMoved = false;
};

}  // namespace ogsgg
