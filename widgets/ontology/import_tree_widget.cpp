#include "widgets/ontology/import_tree_widget.h"

#include <QHeaderView>
#include <vector>

namespace ogsgg {

ImportTreeWidget::ImportTreeWidget(QWidget* parent) : QTreeWidget(parent) {
  setObjectName(QStringLiteral("importTree"));
  setColumnCount(3);
  setHeaderLabels({tr("Ontology"), tr("Status"), tr("File / where it looked")});
  header()->setStretchLastSection(true);
}

void ImportTreeWidget::setOntology(const Ontology* ontology) {
  clear();
  m_unresolved = 0;
  if (!ontology) return;
  const auto& records = ontology->imports();
  std::vector<QTreeWidgetItem*> items(records.size(), nullptr);
  for (size_t i = 0; i < records.size(); ++i) {
    const ImportRecord& r = records[i];
    QTreeWidgetItem* parentItem = r.parent >= 0 ? items[static_cast<size_t>(r.parent)] : nullptr;
    auto* item = parentItem ? new QTreeWidgetItem(parentItem) : new QTreeWidgetItem(this);
    items[i] = item;
    item->setText(0, r.iri.empty() ? tr("(no ontology IRI)") : QString::fromStdString(r.iri));
    item->setText(1, QString::fromUtf8(importStatusName(r.status)));
    QString where = QString::fromStdString(r.path);
    if (!r.how.empty() && r.status == ImportRecord::Status::Loaded) where += QStringLiteral("  (") + QString::fromStdString(r.how) + QStringLiteral(")");
    item->setText(2, where);
    item->setToolTip(2, where);
    if (r.status == ImportRecord::Status::Unresolved) {
      ++m_unresolved;
      for (int c = 0; c < 3; ++c) item->setForeground(c, QColor(0xb0, 0x20, 0x10));
      item->setText(2, tr("not found offline"));
      for (const std::string& place : r.searched) {
        auto* looked = new QTreeWidgetItem(item);
        looked->setText(0, tr("looked in"));
        looked->setText(2, QString::fromStdString(place));
        looked->setToolTip(2, QString::fromStdString(place));
      }
    }
  }
  expandAll();
  resizeColumnToContents(0);
}

}  // namespace ogsgg
