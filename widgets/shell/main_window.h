#pragma once
// The studio's main window: a shell that assembles the feature widgets (annotation, ontology) and
// owns the menus, actions, projects and the save / recover / close-with-changes flow.

#include <functional>
#include <memory>
#include <optional>

#include <QMainWindow>

#include "core/ontology/ontology.h"
#include "widgets/shell/project_file.h"

class QLabel;
class QTabWidget;

class QAction;

namespace ogsgg {

class AnnotateWorkspace;
class AnnotationDocument;
class AssistController;
class KeySheet;
class OntologyPanel;
class PredictPanel;
class ComparePanel;
class ReviewPanel;
struct CompareActionsContext;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  /** Loads an ontology; on failure keeps the current one and shows the error in the window. */
  bool openOntology(const QString& path);
  /** Ontology + dataset (+ image folder; default: images/ beside the dataset). Offers a newer autosave. */
  bool openProject(const Project& project);
  bool openProjectFile(const QString& path);
  /** Who annotates (File → Annotator Name): kept in the project and the settings, recorded in each edited image. */
  void setAnnotator(const QString& name);
  bool openImageFolder(const QString& dir);
  bool save();

  OntologyPanel* ontologyPanel() const { return m_ontologyPanel; }
  AnnotateWorkspace* workspace() const { return m_workspace; }
  PredictPanel* predictPanel() const { return m_predict; }
  AssistController* assist() const { return m_assist; }
  ReviewPanel* reviewPanel() const { return m_review; }
  ComparePanel* comparePanel() const { return m_compare; }
  /** File → Compare With… on this file (a Label Studio export: `annotator`'s annotation). */
  bool compareWith(const QString& path, const QString& annotator = {});
  AnnotationDocument* document() const { return m_document; }
  QTabWidget* tabs() const { return m_tabs; }
  std::shared_ptr<const Ontology> ontology() const { return m_ontology; }
  QString lastError() const { return m_lastError; }
  /** The key list (F1) while it exists. */
  KeySheet* shortcutSheet() const { return m_shortcuts; }
  Project project() const { return m_project; }
  /** Tests and scripts: answer the "recover the autosave?" and "save changes?" questions without a dialog. */
  void setRecoveryAnswer(std::function<bool(const QString& dataset)> answer) { m_recoveryAnswer = std::move(answer); }
  void setCloseAnswer(std::function<int()> answer) { m_closeAnswer = std::move(answer); }
  /** Which annotator of a Label Studio export with several to open (tests answer without a dialog); "" cancels. */
  void setAnnotatorAnswer(std::function<QString(const QStringList& annotators)> answer) { m_annotatorAnswer = std::move(answer); }

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildMenus();
  void showError(const QString& message);
  /** The banner goes once something opened cleanly. */
  void clearError();
  void rememberProject(const Project& project);
  void refreshRecentMenu();
  void updateTitle();
  void showShortcuts();
  void applyAnnotateNext();
  CompareActionsContext compareContext();
  bool confirmDiscard();

  AnnotationDocument* m_document;
  OntologyPanel* m_ontologyPanel;
  AnnotateWorkspace* m_workspace;
  PredictPanel* m_predict;
  AssistController* m_assist;
  ReviewPanel* m_review = nullptr;
  ComparePanel* m_compare = nullptr;
  QAction* m_sortAnnotateNext = nullptr;
  QTabWidget* m_tabs;
  QLabel* m_errorBanner;
  class QMenu* m_recentMenu = nullptr;
  KeySheet* m_shortcuts = nullptr;  // the key list (F1), a child window
  std::shared_ptr<const Ontology> m_ontology;
  QString m_lastError;
  Project m_project;
  std::function<bool(const QString&)> m_recoveryAnswer;
  std::function<int()> m_closeAnswer;
  std::function<QString(const QStringList&)> m_annotatorAnswer;
};

}  // namespace ogsgg
