#pragma once
// The studio's menu entries and keys for model assistance, and the wiring that keeps the canvas's review
// drawing in step with the assist controller. Detection and suggestion keys act anywhere in the window;
// the review keys (Enter / A accept, X reject, Tab next) only while the canvas has focus and something is
// under review, so they never take a key from a picker or the image list. What is under review is drawn
// on the canvas and said in the workspace's review line. `file` gets the entries that open files
// (Open Detector, Import Proposals, Open Suggestion Model), `tools` the ones that act.

#include <functional>

#include <QString>

class QMenu;
class QWidget;

namespace ogsgg {

class AnnotateWorkspace;
class AnnotationCanvas;
class AnnotationDocument;
class AssistController;

struct AssistActionsContext {
  AssistController* assist;
  AnnotateWorkspace* workspace;
  AnnotationCanvas* canvas;
  AnnotationDocument* document;
  QWidget* window;  // parent of the file dialogs and owner of the actions
  std::function<void(const QString&)> showError, showStatus;
};

void addAssistActions(QMenu* file, QMenu* tools, const AssistActionsContext& context);

}  // namespace ogsgg
