#include "widgets/annotate/choice_popup.h"

#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QSortFilterProxyModel>
#include <QStandardItemModel>
#include <QVBoxLayout>

namespace ogsgg {

/** Filters the choices by the typed text and sorts them by how well they match (ties: the order given). */
class ChoiceFilterModel : public QSortFilterProxyModel {
 public:
  using QSortFilterProxyModel::QSortFilterProxyModel;
  void setQuery(const QString& query) {
    m_query = query.trimmed();
    invalidate();
  }
  void setDetailSearchable(bool on) {
    m_detail = on;
    invalidate();
  }
  /** 0: the text starts with the query; 1: one of its words does; 2: it holds it; 3: its detail does; −1: no match. */
  int rank(const QModelIndex& source) const {
    if (m_query.isEmpty()) return 0;
    const QString text = source.data(ChoicePopup::TextRole).toString();
    const qsizetype at = text.indexOf(m_query, 0, Qt::CaseInsensitive);
    if (at == 0) return 0;
    if (at > 0) {
      for (qsizetype i = at; i >= 0; i = text.indexOf(m_query, i + 1, Qt::CaseInsensitive)) {
        const QChar before = text.at(i - 1);
        if (i > 0 && (before.isSpace() || before == QLatin1Char('_') || before == QLatin1Char('-'))) return 1;
      }
      return 2;
    }
    if (m_detail && source.data(ChoicePopup::DetailRole).toString().contains(m_query, Qt::CaseInsensitive)) return 3;
    return -1;
  }

 protected:
  bool filterAcceptsRow(int row, const QModelIndex& parent) const override { return rank(sourceModel()->index(row, 0, parent)) >= 0; }
  bool lessThan(const QModelIndex& a, const QModelIndex& b) const override {
    const int ra = rank(a), rb = rank(b);
    return ra != rb ? ra < rb : a.row() < b.row();
  }

 private:
  QString m_query;
  bool m_detail = false;
};

ChoicePopup::ChoicePopup(const QString& title, QWidget* parent)
    : QFrame(parent), m_filter(new QLineEdit), m_list(new QListView), m_model(new QStandardItemModel(this)), m_proxy(new ChoiceFilterModel(this)) {
  setFrameShape(QFrame::StyledPanel);
  setAutoFillBackground(true);
  setObjectName(QStringLiteral("choicePopup"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(6, 6, 6, 6);
  auto* heading = new QLabel(title);
  heading->setStyleSheet(QStringLiteral("font-weight:bold;"));
  layout->addWidget(heading);
  m_filter->setPlaceholderText(tr("Type to filter; Enter picks, Esc cancels"));
  layout->addWidget(m_filter);
  m_proxy->setSourceModel(m_model);
  m_proxy->setDynamicSortFilter(true);
  m_proxy->sort(0);
  m_list->setModel(m_proxy);
  m_list->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_list->setUniformItemSizes(true);
  layout->addWidget(m_list);
  resize(380, 300);
  connect(m_filter, &QLineEdit::textChanged, this, [this](const QString& text) {
    m_proxy->setQuery(text);
    if (m_proxy->rowCount() > 0) m_list->setCurrentIndex(m_proxy->index(0, 0));
  });
  connect(m_list, &QListView::activated, this, [this] { takeCurrent(); });
  m_filter->installEventFilter(this);
  m_list->installEventFilter(this);
  hide();
}

void ChoicePopup::setDetailSearchable(bool on) { m_proxy->setDetailSearchable(on); }

void ChoicePopup::setChoices(const std::vector<Choice>& choices) {
  m_model->clear();
  for (const Choice& c : choices) {
    const QString detail = !c.warning.isEmpty() ? QStringLiteral("⚠ ") + c.warning : c.detail;
    auto* item = new QStandardItem(detail.isEmpty() || detail == c.text ? c.text : c.text + QStringLiteral("    ") + detail);
    item->setData(c.text, TextRole);
    item->setData(c.allowed, AllowedRole);
    item->setData(c.detail, DetailRole);
    item->setData(c.warning, WarningRole);
    item->setToolTip(detail);
    if (!c.allowed) item->setForeground(QColor(150, 150, 150));
    else if (!c.warning.isEmpty()) item->setForeground(QColor(190, 100, 0));
    m_model->appendRow(item);
  }
}

QStringList ChoicePopup::shown() const {
  QStringList out;
  for (int r = 0; r < m_proxy->rowCount(); ++r) out << m_proxy->index(r, 0).data(TextRole).toString();
  return out;
}

void ChoicePopup::showAt(const QPoint& at) {
  m_filter->clear();
  m_proxy->setQuery(QString());
  if (m_proxy->rowCount() > 0) m_list->setCurrentIndex(m_proxy->index(0, 0));
  QPoint p = at;
  if (parentWidget()) {
    p.setX(std::max(0, std::min(p.x(), parentWidget()->width() - width())));
    p.setY(std::max(0, std::min(p.y(), parentWidget()->height() - height())));
  }
  move(p);
  show();
  raise();
  m_filter->setFocus();
}

void ChoicePopup::cancel() {
  hide();
  emit cancelled();
}

bool ChoicePopup::eventFilter(QObject* watched, QEvent* event) {
  if (watched != m_filter && watched != m_list) return QFrame::eventFilter(watched, event);
  // Escape is the window's "select mode" shortcut too: while the popup has the focus, the key is ours.
  if (event->type() == QEvent::ShortcutOverride) {
    auto* key = static_cast<QKeyEvent*>(event);
    if (key->key() == Qt::Key_Escape || key->key() == Qt::Key_Return || key->key() == Qt::Key_Enter) {
      event->accept();
      return true;
    }
  }
  if (event->type() == QEvent::KeyPress) {
    auto* key = static_cast<QKeyEvent*>(event);
    const int rows = m_proxy->rowCount();
    const int row = m_list->currentIndex().isValid() ? m_list->currentIndex().row() : -1;
    switch (key->key()) {
      case Qt::Key_Return:
      case Qt::Key_Enter: takeCurrent(); return true;
      case Qt::Key_Escape: cancel(); return true;
      case Qt::Key_Down: if (rows) m_list->setCurrentIndex(m_proxy->index(std::min(rows - 1, row + 1), 0)); return true;
      case Qt::Key_Up: if (rows) m_list->setCurrentIndex(m_proxy->index(std::max(0, row - 1), 0)); return true;
      default: break;
    }
  }
  return QFrame::eventFilter(watched, event);
}

void ChoicePopup::takeCurrent() {
  QModelIndex index = m_list->currentIndex();
  if (!index.isValid() && m_proxy->rowCount() > 0) index = m_proxy->index(0, 0);
  if (!index.isValid()) return;
  hide();
  emit chosen(index.data(TextRole).toString(), index.data(AllowedRole).toBool());
}

}  // namespace ogsgg
