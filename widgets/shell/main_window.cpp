#include "widgets/shell/main_window.h"

#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QStatusBar>
#include <QVBoxLayout>

#include "widgets/ontology/ontology_panel.h"

namespace ogsgg {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), m_ontologyPanel(new OntologyPanel), m_errorBanner(new QLabel) {
  setWindowTitle(tr("OG-SGG Studio"));
  m_errorBanner->setObjectName(QStringLiteral("errorBanner"));
  m_errorBanner->setWordWrap(true);
  m_errorBanner->setStyleSheet(QStringLiteral("background:#fde2e1; color:#8a1c12; padding:6px;"));
  m_errorBanner->hide();

  auto* central = new QWidget;
  auto* layout = new QVBoxLayout(central);
  layout->addWidget(m_errorBanner);
  layout->addWidget(m_ontologyPanel, 1);
  setCentralWidget(central);

  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open Ontology..."), this, &MainWindow::chooseOntology);
  open->setShortcut(QKeySequence::Open);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), qApp, &QApplication::quit);
  quit->setShortcut(QKeySequence::Quit);
  statusBar()->showMessage(tr("Open an OWL ontology (RDF/XML, Turtle or N-Triples) with Ctrl+O"));
  resize(1200, 760);
}

void MainWindow::chooseOntology() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open Ontology"), QString(),
                                                    tr("OWL ontologies (*.owl *.rdf *.ttl *.nt);;All files (*)"));
  if (!path.isEmpty()) openOntology(path);
}

bool MainWindow::openOntology(const QString& path) {
  auto loaded = Ontology::load(path.toStdString());
  if (!loaded) {
    m_lastError = QString::fromStdString(loaded.error().what());
    m_errorBanner->setText(tr("Could not open the ontology: %1").arg(m_lastError));
    m_errorBanner->show();
    return false;
  }
  m_lastError.clear();
  m_errorBanner->hide();
  m_ontology = std::make_shared<const Ontology>(std::move(loaded).value());
  m_ontologyPanel->setOntology(m_ontology);
  setWindowTitle(tr("%1 - OG-SGG Studio").arg(QFileInfo(path).fileName()));
  int notes = static_cast<int>(m_ontology->report().size());
  statusBar()->showMessage(tr("%1: %2 classes, %3 predicates, %4 notes")
                               .arg(path)
                               .arg(m_ontology->declaredClasses().size())
                               .arg(m_ontology->propertyCount())
                               .arg(notes));
  return true;
}

}  // namespace ogsgg
