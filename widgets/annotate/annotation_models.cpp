#include "widgets/annotate/annotation_models.h"

#include <QColor>

#include "widgets/annotate/annotation_canvas.h"
#include "widgets/annotate/annotation_document.h"

namespace ogsgg {

QString counted(qsizetype n, const QString& one, const QString& many) { return QStringLiteral("%1 %2").arg(n).arg(n == 1 ? one : many); }

ImageListModel::ImageListModel(AnnotationDocument* document, QObject* parent) : QAbstractListModel(parent), m_document(document) {
  connect(document, &AnnotationDocument::reset, this, [this] {
    beginResetModel();
    m_place.clear();
    endResetModel();
  });
  connect(document, &AnnotationDocument::imageEdited, this, [this](int i) { emit dataChanged(index(i), index(i)); });
}

void ImageListModel::setAnnotateNext(std::vector<int> place) {
  m_place = std::move(place);
  if (rowCount() > 0) emit dataChanged(index(0), index(rowCount() - 1), {SortRole, Qt::ToolTipRole});
}

int ImageListModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : m_document->imageCount(); }

void ImageListModel::setAgreement(std::vector<double> agreement) {
  m_agreement = std::move(agreement);
  if (rowCount() > 0) emit dataChanged(index(0), index(rowCount() - 1), {Qt::DisplayRole});
}

QVariant ImageListModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= m_document->imageCount()) return {};
  const SceneGraph& g = m_document->image(index.row());
  const size_t problems = m_document->violations(index.row()).size();
  const size_t proposals = m_document->assist(index.row()).proposals.size();
  const QString state = problems ? tr("has violations") : !g.triplets.empty() ? tr("annotated") : tr("not started");
  switch (role) {
    case Qt::DisplayRole: {
      const double agree = static_cast<size_t>(index.row()) < m_agreement.size() ? m_agreement[static_cast<size_t>(index.row())] : -1;
      return tr("%1   %2, %3%4%5%6")
          .arg(QString::fromStdString(g.id), counted(static_cast<qsizetype>(g.objects.size()), tr("object"), tr("objects")),
               counted(static_cast<qsizetype>(g.triplets.size()), tr("triplet"), tr("triplets")),
               problems ? QStringLiteral(", ") + counted(static_cast<qsizetype>(problems), tr("violation"), tr("violations")) : QString(),
               proposals ? QStringLiteral(", ") + counted(static_cast<qsizetype>(proposals), tr("proposal"), tr("proposals")) : QString(),
               agree >= 0 ? tr(", agreement %1").arg(agree, 0, 'f', 2) : QString());
    }
    case Qt::DecorationRole: return problems ? QColor(214, 39, 40) : !g.triplets.empty() ? QColor(44, 160, 44) : QColor(170, 170, 170);
    case Qt::ToolTipRole: {
      const int place = static_cast<size_t>(index.row()) < m_place.size() ? m_place[static_cast<size_t>(index.row())] : -1;
      return tr("Image %1: %2").arg(QString::fromStdString(g.id), state) + (place >= 0 ? tr("; annotate next: #%1").arg(place + 1) : QString());
    }
    case SortRole: {
      const int place = static_cast<size_t>(index.row()) < m_place.size() ? m_place[static_cast<size_t>(index.row())] : -1;
      return place >= 0 ? place : static_cast<int>(m_place.size()) + index.row();
    }
    case StateRole: return state;
    case FilterRole: return QString::fromStdString(g.id) + QLatin1Char('\n') + state + (proposals ? tr("\nhas proposals") : QString());
    default: return {};
  }
}

template <class Base>
ImageItemModel<Base>::ImageItemModel(AnnotationDocument* document, QObject* parent) : Base(parent), m_document(document) {
  auto refresh = [this] {
    this->beginResetModel();
    if (m_image >= m_document->imageCount()) m_image = -1;
    this->endResetModel();
  };
  QObject::connect(document, &AnnotationDocument::reset, this, refresh);
  QObject::connect(document, &AnnotationDocument::imageEdited, this, [this, refresh](int i) {
    if (i == m_image) refresh();
  });
}
template class ImageItemModel<QAbstractListModel>;
template class ImageItemModel<QAbstractTableModel>;

TripletTableModel::TripletTableModel(AnnotationDocument* document, QObject* parent) : ImageItemModel(document, parent) {}

int TripletTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || m_image < 0 ? 0 : static_cast<int>(m_document->image(m_image).triplets.size());
}
int TripletTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant TripletTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal || role != Qt::DisplayRole) return {};
  switch (section) {
    case Subject: return tr("Subject");
    case Predicate: return tr("Predicate");
    case Object: return tr("Object");
    case Status: return tr("Status");
    default: return {};
  }
}

QString TripletTableModel::status(int row) const {
  const Triplet& t = m_document->image(m_image).triplets.at(static_cast<size_t>(row));
  const QString predicate = m_document->predicateName(t.p);
  QStringList found;
  for (const Violation& v : m_document->violations(m_image)) {
    bool involved = false;
    for (const Fact& f : v.facts)
      if (f.asserted && f.s == t.s && f.o == t.o && m_document->ontology() &&
          QString::fromStdString(m_document->ontology()->property(f.property).label) == predicate)
        involved = true;
    if (v.kind == Violation::Kind::UnknownPredicate && v.objects == std::vector<int>{t.s, t.o}) involved = true;
    if (involved) found << QString::fromLatin1(violationKindName(v.kind));
  }
  return found.isEmpty() ? QString() : tr("violates: %1").arg(found.join(QStringLiteral(", ")));
}

QVariant TripletTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || m_image < 0 || index.row() >= rowCount()) return {};
  const Triplet& t = m_document->image(m_image).triplets.at(static_cast<size_t>(index.row()));
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case Subject: return m_document->objectName(m_image, t.s);
      case Predicate: return m_document->predicateName(t.p);
      case Object: return m_document->objectName(m_image, t.o);
      case Status: {
        const QString s = status(index.row());
        return s.isEmpty() ? tr("ok") : s;
      }
      default: return {};
    }
  }
  if (role == Qt::ForegroundRole && index.column() == Status) return status(index.row()).isEmpty() ? QColor(44, 120, 44) : QColor(190, 30, 30);
  return {};
}

ViolationListModel::ViolationListModel(AnnotationDocument* document, QObject* parent) : QAbstractListModel(parent), m_document(document) {
  connect(document, &AnnotationDocument::violationsChanged, this, [this] {
    beginResetModel();
    if (m_image >= m_document->imageCount()) m_image = -1;
    endResetModel();
  });
}

void ViolationListModel::setImage(int image) {
  beginResetModel();
  m_image = image;
  endResetModel();
}

int ViolationListModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || m_image < 0 ? 0 : static_cast<int>(m_document->violations(m_image).size());
}

QVariant ViolationListModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const Violation& v = m_document->violations(m_image).at(static_cast<size_t>(index.row()));
  switch (role) {
    case Qt::DisplayRole:
      return QStringLiteral("%1 — %2").arg(QString::fromStdString(v.axiom), QString::fromStdString(v.explanation));
    case Qt::ToolTipRole: return QString::fromStdString(v.explanation);
    case Qt::DecorationRole: return QColor(214, 39, 40);
    case ObjectsRole: {
      QVariantList objects;
      for (int o : v.objects) objects << o;
      return objects;
    }
    case KindRole: return QString::fromLatin1(violationKindName(v.kind));
    default: return {};
  }
}

ObjectListModel::ObjectListModel(AnnotationDocument* document, QObject* parent) : ImageItemModel(document, parent) {}

int ObjectListModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || m_image < 0 ? 0 : static_cast<int>(m_document->image(m_image).objects.size());
}

QVariant ObjectListModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || m_image < 0 || index.row() >= rowCount()) return {};
  const Box& b = m_document->image(m_image).objects.at(static_cast<size_t>(index.row())).box;
  switch (role) {
    case Qt::DisplayRole: return m_document->objectName(m_image, index.row());
    case Qt::DecorationRole: return boxColor(index.row());
    case Qt::ToolTipRole: return tr("%1 at [%2, %3, %4 × %5]").arg(m_document->objectName(m_image, index.row())).arg(b.x).arg(b.y).arg(b.w).arg(b.h);
    default: return {};
  }
}

}  // namespace ogsgg
