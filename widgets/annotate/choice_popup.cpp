#include "widgets/annotate/choice_popup.h"

#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QSortFilterProxyModel>
#include <QStandardItemModel>
#include <QVBoxLayout>

namespace ogsgg {

ChoicePopup::ChoicePopup(const QString& title, QWidget* parent)
    : QFrame(parent), m_filter(new QLineEdit), m_list(new QListView), m_model(new QStandardItemModel(this)), m_proxy(new QSortFilterProxyModel(this)) {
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
  m_proxy->setFilterCaseSensitivity(Qt::CaseInsensitive);
  m_list->setModel(m_proxy);
  m_list->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_list->setUniformItemSizes(true);
  layout->addWidget(m_list);
  resize(340, 300);
  connect(m_filter, &QLineEdit::textChanged, this, [this](const QString& text) {
    m_proxy->setFilterFixedString(text);
    if (m_proxy->rowCount() > 0) m_list->setCurrentIndex(m_proxy->index(0, 0));
  });
  connect(m_list, &QListView::activated, this, [this] { takeCurrent(); });
  m_filter->installEventFilter(this);
  hide();
}

void ChoicePopup::setChoices(const std::vector<Choice>& choices) {
  m_model->clear();
  for (const Choice& c : choices) {
    auto* item = new QStandardItem(c.detail.isEmpty() || c.detail == c.text ? c.text : c.text + QStringLiteral("    ") + c.detail);
    item->setData(c.text, Qt::UserRole);
    item->setData(c.allowed, Qt::UserRole + 1);
    item->setToolTip(c.detail);
    if (!c.allowed) item->setForeground(QColor(150, 150, 150));
    m_model->appendRow(item);
  }
}

void ChoicePopup::showAt(const QPoint& at) {
  m_filter->clear();
  m_proxy->setFilterFixedString(QString());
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

bool ChoicePopup::eventFilter(QObject* watched, QEvent* event) {
  if (watched == m_filter && event->type() == QEvent::KeyPress) {
    auto* key = static_cast<QKeyEvent*>(event);
    const int rows = m_proxy->rowCount();
    const int row = m_list->currentIndex().isValid() ? m_list->currentIndex().row() : -1;
    switch (key->key()) {
      case Qt::Key_Return:
      case Qt::Key_Enter: takeCurrent(); return true;
      case Qt::Key_Escape: hide(); emit cancelled(); return true;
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
  emit chosen(index.data(Qt::UserRole).toString(), index.data(Qt::UserRole + 1).toBool());
}

}  // namespace ogsgg
