#pragma once
// Item models over the annotation document: the image list (with each image's state), the current
// image's triplets (with their validation status), its violations and its objects.

#include <vector>

#include <QAbstractListModel>
#include <QAbstractTableModel>

namespace ogsgg {

class AnnotationDocument;

/** "1 violation", "3 violations": a count with its noun in the right number. */
QString counted(qsizetype n, const QString& one, const QString& many);

class ImageListModel : public QAbstractListModel {
  Q_OBJECT
 public:
  enum Role {
    StateRole = Qt::UserRole + 1,  // "not started", "annotated", "has violations"
    FilterRole,                    // what the image filter matches: the id and the state words, never the counts
    SortRole,                      // the list's order: the dataset's, or the "annotate next" ranking first
  };
  explicit ImageListModel(AnnotationDocument* document, QObject* parent = nullptr);
  /** Per image its place in the "annotate next" ranking (0 = first), or -1 (not ranked: after the ranked ones, in the
   *  dataset's order); empty: the dataset's order. */
  void setAnnotateNext(std::vector<int> place);
  bool sortsByAnnotateNext() const { return !m_place.empty(); }
  /** Per image its agreement with a compared annotation (Compare With…), shown in its line; −1 or empty: none. */
  void setAgreement(std::vector<double> agreement);
  int rowCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;

 private:
  AnnotationDocument* m_document;
  std::vector<int> m_place;
  std::vector<double> m_agreement;
};

/** What an item model over one image of the document shares: the image shown (setImage), and a reset when a
 *  new dataset comes or that image is edited. Instantiated for list and table models (annotation_models.cpp). */
template <class Base>
class ImageItemModel : public Base {
 public:
  void setImage(int image) {
    this->beginResetModel();
    m_image = image;
    this->endResetModel();
  }
  int image() const { return m_image; }

 protected:
  ImageItemModel(AnnotationDocument* document, QObject* parent);
  AnnotationDocument* m_document;
  int m_image = -1;
};
extern template class ImageItemModel<QAbstractListModel>;
extern template class ImageItemModel<QAbstractTableModel>;

class TripletTableModel : public ImageItemModel<QAbstractTableModel> {
  Q_OBJECT
 public:
  enum Column { Subject, Predicate, Object, Status, ColumnCount };
  explicit TripletTableModel(AnnotationDocument* document, QObject* parent = nullptr);
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
  /** The violations a triplet takes part in, as one line ("" when it is fine). */
  QString status(int triplet) const;
};

class ViolationListModel : public QAbstractListModel {
  Q_OBJECT
 public:
  enum Role { ObjectsRole = Qt::UserRole + 1, KindRole };
  explicit ViolationListModel(AnnotationDocument* document, QObject* parent = nullptr);
  void setImage(int image);
  int rowCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;

 private:
  AnnotationDocument* m_document;
  int m_image = -1;
};

/** The current image's objects ("chair 2"), for the object list: every box reachable, covered or not. */
class ObjectListModel : public ImageItemModel<QAbstractListModel> {
  Q_OBJECT
 public:
  explicit ObjectListModel(AnnotationDocument* document, QObject* parent = nullptr);
  int rowCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
};

}  // namespace ogsgg
