#pragma once
// The annotation feature: image list, canvas, triplet table, validation panel and object list around one
// AnnotationDocument, with the class and predicate pickers.

#include <functional>
#include <vector>

#include <QSet>
#include <QWidget>

#include "core/ontology/pair_predicates.h"

class QLabel;
class QLineEdit;
class QListView;
class QSortFilterProxyModel;
class QTableView;

namespace ogsgg {

class AnnotationCanvas;
class AnnotationDocument;
class ChoicePopup;
class ImageListModel;
class ObjectListModel;
class TripletTableModel;
class ViolationListModel;

class AnnotateWorkspace : public QWidget {
  Q_OBJECT
 public:
  /** The answers to "the ontology refuses this triplet: create it anyway?". */
  enum class RefusedAnswer { Cancel, Create, CreateAndStopAsking };
  explicit AnnotateWorkspace(AnnotationDocument* document, QWidget* parent = nullptr);

  void setImage(int image);
  int currentImage() const { return m_image; }
  void nextImage();
  void previousImage();
  void deleteSelection();
  /** Opens the predicate picker to change a triplet's predicate (as a double-click on its row does). */
  void editTripletAt(int row) { editTriplet(row); }
  /** Selects a violation of the current image in the panel and highlights its objects, as a click does. */
  void showViolation(int row);
  /** The image list in "annotate next" order (place per image, -1: not ranked), or, empty, in the dataset's. */
  void setAnnotateNext(std::vector<int> place);
  /** Per image its agreement with a compared annotation, shown in the image list (empty: none). */
  void setAgreement(std::vector<double> agreement);

  AnnotationCanvas* canvas() const { return m_canvas; }
  /** The class picker for something other than a drawn box (relabelling a proposal as it is accepted). */
  void pickClass(const QPoint& viewportAt, std::function<void(const QString&)> then);
  QListView* imageList() const { return m_imageList; }
  QLineEdit* imageFilter() const { return m_filter; }
  /** The current image's objects: selecting one selects it on the canvas (in relation mode: picks it). The main window docks it. */
  QListView* objectList() const { return m_objects; }
  /** The line over the canvas that says what is under review ("Suggestion 2 of 9: person 1 sitting on chair 2, score 0.83"). */
  QLabel* reviewLine() const { return m_reviewLine; }
  void setReviewLine(const QString& text);
  QLabel* progressLabel() const { return m_progress; }
  QLabel* datasetViolationsLabel() const { return m_datasetCount; }
  ChoicePopup* classPicker() const { return m_classPicker; }
  ChoicePopup* predicatePicker() const { return m_predicatePicker; }
  ImageListModel* imageModel() const { return m_imageModel; }
  TripletTableModel* tripletModel() const { return m_tripletModel; }
  ViolationListModel* violationModel() const { return m_violationModel; }
  /** Asked before a triplet the ontology refuses is created, unless the user said "don't ask again" for its
   *  predicate (until the studio closes). Tests answer without a dialog. */
  void setConfirmRefused(std::function<RefusedAnswer(const QString& predicate, const QString& reason)> ask) { m_confirmRefused = std::move(ask); }
  /** The predicates whose refusals are no longer asked about. */

 signals:
  void imageChanged(int image);

 private:
  void updateCounts();
  void showClassPicker(const QRectF& box, const QPoint& at);
  void showPredicatePicker(int subject, int object, const QPoint& at);
  void editTriplet(int row);
  bool confirmRefused(const QString& predicate);
  void applyImageFilter(const QString& text);
  void stepInList(int step);

  AnnotationDocument* m_document;
  int m_image = -1;
  AnnotationCanvas* m_canvas;
  QLineEdit* m_filter;
  QListView* m_imageList;
  QSortFilterProxyModel* m_imageProxy;
  QLabel* m_progress;
  QTableView* m_triplets;
  QListView* m_violations;
  QLabel* m_datasetCount;
  QLabel* m_hint;
  ChoicePopup* m_classPicker;
  ChoicePopup* m_predicatePicker;
  ImageListModel* m_imageModel;
  TripletTableModel* m_tripletModel;
  ViolationListModel* m_violationModel;
  QListView* m_objects;
  ObjectListModel* m_objectModel;
  QLabel* m_reviewLine;
  QStringList m_recentClasses;
  QRectF m_pendingBox;
  std::function<void(const QString&)> m_classThen;  // set while the class picker serves pickClass()
  int m_pendingSubject = -1, m_pendingObject = -1;
  std::vector<PairPredicate> m_offered;  // what the predicate picker shows, with the reasons
  int m_editedTriplet = -1;  // the triplet row whose predicate the picker changes, or −1 for a new triplet
  bool m_filtering = false;  // the image filter is re-filtering: the list's current row moves, the image does not
  QSet<QString> m_unasked;  // "don't ask again for this predicate"
  std::function<RefusedAnswer(const QString&, const QString&)> m_confirmRefused;
};

}  // namespace ogsgg
