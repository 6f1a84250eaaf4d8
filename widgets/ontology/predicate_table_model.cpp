#include "widgets/ontology/predicate_table_model.h"

#include <QStringList>

#include "core/ontology/ontology_report.h"

namespace ogsgg {
namespace {

QString labels(const Ontology& onto, const std::vector<int>& properties) {
  QStringList out;
  for (int p : properties) out << QString::fromStdString(onto.property(p).label);
  return out.isEmpty() ? QStringLiteral("-") : out.join(QStringLiteral(", "));
}

QString origins(const Ontology& onto, const std::vector<AxiomSource>& axioms) {
  QStringList out;
  for (const AxiomSource& a : axioms)
    out << QString::fromStdString(onto.describe(a.expr) + (a.via.empty() ? " (declared)" : " (" + a.via + ")"));
  return out.join(QStringLiteral("\n"));
}

}  // namespace

PredicateTableModel::PredicateTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void PredicateTableModel::setOntology(std::shared_ptr<const Ontology> ontology) {
  beginResetModel();
  m_ontology = std::move(ontology);
  endResetModel();
}

int PredicateTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() || !m_ontology ? 0 : m_ontology->propertyCount();
}

int PredicateTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant PredicateTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || !m_ontology) return {};
  const Ontology& onto = *m_ontology;
  const ObjectProperty& p = onto.property(index.row());
  if (role == Qt::DisplayRole) {
    switch (index.column()) {
      case Label: return QString::fromStdString(p.label);
      case Characteristics: return QString::fromStdString(characteristicsText(p));
      case Inverse: return labels(onto, p.inverses);
      case SuperProperties: return labels(onto, p.superProperties);
      case Domain: return QString::fromStdString(onto.describe(p.domains));
      case Range: return QString::fromStdString(onto.describe(p.ranges));
      default: return {};
    }
  }
  if (role == Qt::ToolTipRole) {
    if (index.column() == Domain) return origins(onto, p.domains);
    if (index.column() == Range) return origins(onto, p.ranges);
    return QString::fromStdString(p.iri);
  }
  return {};
}

QVariant PredicateTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (orientation == Qt::Vertical) return section + 1;
  switch (section) {
    case Label: return tr("Predicate");
    case Characteristics: return tr("Characteristics");
    case Inverse: return tr("Inverse of");
    case SuperProperties: return tr("Subproperty of");
    case Domain: return tr("Domain");
    case Range: return tr("Range");
    default: return {};
  }
}

}  // namespace ogsgg
