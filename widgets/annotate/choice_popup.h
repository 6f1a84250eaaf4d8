#pragma once
// A type-to-filter popup list (the class picker and the predicate picker): what the typed letters start
// comes first, then choices with a word that starts with them, then those that hold them elsewhere (and,
// where the details are searchable, choices whose detail holds them: a class's hierarchy path). Enter takes
// the first visible choice (or the highlighted one), Escape cancels. Choices can be greyed with a reason,
// or marked with a warning, shown as their tooltip and detail line; they stay pickable (the ontology may be
// what is wrong).

#include <QFrame>
#include <vector>

class QLineEdit;
class QListView;
class QStandardItemModel;

namespace ogsgg {

class ChoiceFilterModel;

struct Choice {
  QString text;
  QString detail;   // hierarchy path, or why the ontology refuses it
  bool allowed = true;
  QString warning;  // allowed, but a conflict with what is annotated (a functional predicate's second object)
};

class ChoicePopup : public QFrame {
  Q_OBJECT
 public:
  enum Role { TextRole = Qt::UserRole, AllowedRole, DetailRole, WarningRole };
  explicit ChoicePopup(const QString& title, QWidget* parent = nullptr);
  void setChoices(const std::vector<Choice>& choices);
  /** Whether typed letters also find choices by their detail (on for the class picker's hierarchy paths). */
  void setDetailSearchable(bool on);
  /** Shows the popup at a point of the parent widget, with an empty filter and keyboard focus. */
  void showAt(const QPoint& at);
  QLineEdit* filter() const { return m_filter; }
  QListView* list() const { return m_list; }
  QStandardItemModel* model() const { return m_model; }
  /** The choices as shown now, best match first. */
  QStringList shown() const;

 signals:
  void chosen(const QString& text, bool allowed);
  void cancelled();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void takeCurrent();
  void cancel();

  QLineEdit* m_filter;
  QListView* m_list;
  QStandardItemModel* m_model;
  ChoiceFilterModel* m_proxy;
};

}  // namespace ogsgg
