#pragma once
// The studio's key list (Help → Keyboard Shortcuts, F1): a child window of the main window, so it closes
// with it and never keeps the studio running. Esc closes it, even though Esc is also the main window's
// "select mode" key (a child window's keys go to its parent's shortcuts first).

#include <QDialog>

namespace ogsgg {

class KeySheet : public QDialog {
  Q_OBJECT
 public:
  explicit KeySheet(QWidget* parent);

 protected:
  bool event(QEvent* event) override;
};

}  // namespace ogsgg
