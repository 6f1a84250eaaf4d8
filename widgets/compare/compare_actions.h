#pragma once
// The studio's entries for comparing two annotations (File → Compare With…, Stop Comparing; View → Sort Images by
// Agreement) and the wiring that keeps the Compare panel, the canvas and the image list in step.

#include <functional>

#include <QString>

class QAction;
class QDockWidget;
class QMenu;
class QWidget;

namespace ogsgg {

class AnnotateWorkspace;
class ComparePanel;

struct CompareActionsContext {
  ComparePanel* panel;
  AnnotateWorkspace* workspace;
  QDockWidget* dock;
  QWidget* window;  // parent of the dialogs and owner of the actions
  std::function<void(const QString&)> showError, showStatus;
};

void addCompareActions(QMenu* file, const CompareActionsContext& context);
void addCompareViewActions(QMenu* view, const CompareActionsContext& context);
/** Reads the second annotation (any readable dataset; a Label Studio export's `annotator`, asked for when it has
    several and none is given) and compares the document with it. False, and the error said, when it cannot be read. */
bool openComparison(const CompareActionsContext& context, const QString& path, const QString& annotator = {});

}  // namespace ogsgg
