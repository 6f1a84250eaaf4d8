#pragma once
// The studio's main window: a shell that assembles the feature widgets and owns the actions.

#include <memory>

#include <QMainWindow>

#include "core/ontology/ontology.h"

class QLabel;

namespace ogsgg {

class OntologyPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);

  /** Loads an ontology; on failure keeps the current one and shows the error in the window. */
  bool openOntology(const QString& path);
  OntologyPanel* ontologyPanel() const { return m_ontologyPanel; }
  std::shared_ptr<const Ontology> ontology() const { return m_ontology; }
  QString lastError() const { return m_lastError; }

 private:
  void chooseOntology();

  OntologyPanel* m_ontologyPanel;
  QLabel* m_errorBanner;
  std::shared_ptr<const Ontology> m_ontology;
  QString m_lastError;
};

}  // namespace ogsgg
