#pragma once
// The import tree of the loaded ontology: each owl:imports edge, how it was resolved, and for an
// unresolved one every place that was searched.

#include <QTreeWidget>

#include "core/ontology/ontology.h"

namespace ogsgg {

class ImportTreeWidget : public QTreeWidget {
  Q_OBJECT
 public:
  explicit ImportTreeWidget(QWidget* parent = nullptr);
  void setOntology(const Ontology* ontology);
  int unresolvedCount() const { return m_unresolved; }

 private:
  int m_unresolved = 0;
};

}  // namespace ogsgg
