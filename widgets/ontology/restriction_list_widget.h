#pragma once
// What the ontology says on its classes: each class with restrictions, own and inherited, what each one does
// under the restrictions semantics (prunes, at most one, expected, listed) and where it is stated; then the
// property chains the closure uses.

#include <QTreeWidget>

#include "core/ontology/ontology.h"

namespace ogsgg {

class RestrictionListWidget : public QTreeWidget {
  Q_OBJECT
 public:
  enum Column { Restriction, Use, StatedOn, Where };
  explicit RestrictionListWidget(QWidget* parent = nullptr);
  void setOntology(const Ontology* ontology);
  /** Classes listed (those with any restriction) and chains listed. */
  int classCount() const { return m_classes; }
  int chainCount() const { return m_chains; }

 private:
  int m_classes = 0, m_chains = 0;
};

}  // namespace ogsgg
