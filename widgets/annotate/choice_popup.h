#pragma once
// A type-to-filter popup list (the class picker and the predicate picker): Enter takes the first
// visible choice (or the highlighted one), Escape cancels. Choices can be greyed with a reason shown
// as their tooltip and detail line; they stay pickable (the ontology may be what is wrong).

#include <QFrame>
#include <vector>

class QLineEdit;
class QListView;
class QStandardItemModel;
class QSortFilterProxyModel;

namespace ogsgg {

struct Choice {
  QString text;
  QString detail;   // hierarchy path, or why the ontology refuses it
  bool allowed = true;
};

class ChoicePopup : public QFrame {
  Q_OBJECT
 public:
  explicit ChoicePopup(const QString& title, QWidget* parent = nullptr);
  void setChoices(const std::vector<Choice>& choices);
  /** Shows the popup at a point of the parent widget, with an empty filter and keyboard focus. */
  void showAt(const QPoint& at);
  QLineEdit* filter() const { return m_filter; }
  QListView* list() const { return m_list; }
  QStandardItemModel* model() const { return m_model; }

 signals:
  void chosen(const QString& text, bool allowed);
  void cancelled();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void takeCurrent();

  QLineEdit* m_filter;
  QListView* m_list;
  QStandardItemModel* m_model;
  QSortFilterProxyModel* m_proxy;
};

}  // namespace ogsgg
