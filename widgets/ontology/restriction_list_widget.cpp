#include "widgets/ontology/restriction_list_widget.h"

#include <filesystem>

#include <QHeaderView>

namespace ogsgg {
namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

QString place(const std::string& file, int line) {
  if (file.empty()) return {};
  return qs(std::filesystem::path(file).filename().string() + (line > 0 ? ":" + std::to_string(line) : ""));
}

}  // namespace

RestrictionListWidget::RestrictionListWidget(QWidget* parent) : QTreeWidget(parent) {
  setObjectName(QStringLiteral("restrictionList"));
  setHeaderLabels({tr("Class / restriction"), tr("Use"), tr("Stated on"), tr("Where")});
  setRootIsDecorated(true);
  setUniformRowHeights(true);
  header()->setStretchLastSection(true);
}

void RestrictionListWidget::setOntology(const Ontology* ontology) {
  clear();
  m_classes = m_chains = 0;
  if (!ontology) return;
  for (int c : ontology->declaredClasses()) {
    const auto restrictions = ontology->restrictionsOf(c);
    if (restrictions.empty()) continue;
    ++m_classes;
    auto* cls = new QTreeWidgetItem(this, {qs(ontology->cls(c).label)});
    cls->setToolTip(0, qs(ontology->hierarchyPath(c)));
    for (const auto& [from, r] : restrictions) {
      auto* item = new QTreeWidgetItem(cls, {qs(ontology->describe(*r)), QString::fromUtf8(restrictionUseName(*r)),
                                             from == c ? tr("itself") : qs(ontology->cls(from).label), place(r->file, r->line)});
      item->setToolTip(Where, qs(r->file));
      if (std::string(restrictionUseName(*r)) == "listed") item->setForeground(Use, QColor(0x90, 0x90, 0x90));
    }
  }
  QTreeWidgetItem* chains = nullptr;
  for (int p = 0; p < ontology->propertyCount(); ++p)
    for (size_t k = 0; k < ontology->property(p).chains.size(); ++k) {
      if (!chains) chains = new QTreeWidgetItem(this, {tr("Property chains")});
      ++m_chains;
      new QTreeWidgetItem(chains, {qs(ontology->describeChain(p, k)), tr("closure"), qs(ontology->property(p).label),
                                   place(ontology->files().empty() ? "" : ontology->files()[static_cast<size_t>(ontology->property(p).file)],
                                         ontology->property(p).line)});
    }
  expandAll();
  for (int col = 0; col < columnCount(); ++col) resizeColumnToContents(col);
}

}  // namespace ogsgg
