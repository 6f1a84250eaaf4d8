#include "widgets/compare/compare_actions.h"

#include <algorithm>
#include <numeric>

#include <QAction>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QListWidget>
#include <QMenu>

#include "core/scene/formats/dataset_format.h"
#include "core/scene/formats/label_studio.h"
#include "widgets/annotate/annotate_workspace.h"
#include "widgets/annotate/annotation_canvas.h"
#include "widgets/compare/compare_panel.h"

namespace ogsgg {

namespace {

/** The images, least agreement first (the compared ones before the others). */
std::vector<int> agreementOrder(const std::vector<double>& agreement) {
  std::vector<int> rows(agreement.size());
  std::iota(rows.begin(), rows.end(), 0);
  std::stable_sort(rows.begin(), rows.end(), [&](int a, int b) {
    const double x = agreement[static_cast<size_t>(a)], y = agreement[static_cast<size_t>(b)];
    if ((x < 0) != (y < 0)) return x >= 0;
    return x < y;
  });
  std::vector<int> place(agreement.size(), -1);
  for (size_t r = 0; r < rows.size(); ++r) place[static_cast<size_t>(rows[r])] = static_cast<int>(r);
  return place;
}

}  // namespace

bool openComparison(const CompareActionsContext& c, const QString& path, const QString& annotator) {
  const std::string file = path.toStdString();
  QString name = QFileInfo(path).completeBaseName();
  Result<Dataset> theirs = makeError("");
  const DatasetFormat* format = datasetFormatFor(file);
  if (format && format->name() == "label-studio") {
    auto all = readLabelStudioAnnotators(file);
    if (!all) {
      c.showError(QString::fromStdString(all.error().what()));
      return false;
    }
    QString who = annotator;
    if (who.isEmpty() && all->size() > 1) {
      QStringList names;
      for (const AnnotatorDataset& a : *all) names << QString::fromStdString(a.annotator);
      bool ok = false;
      who = QInputDialog::getItem(c.window, QObject::tr("Compare With"), QObject::tr("%1 holds the annotations of %2 annotators. Compare with whose?")
                                                                          .arg(path)
                                                                          .arg(names.size()),
                                  names, 0, false, &ok);
      if (!ok) return false;
    }
    theirs = readLabelStudio(file, who.toStdString());
    if (!who.isEmpty()) name = who;
  } else {
    theirs = readDataset(file);
  }
  if (!theirs) {
    c.showError(QString::fromStdString(theirs.error().what()));
    return false;
  }
  c.panel->compareWith(std::move(theirs).value(), name);
  c.panel->setImage(c.workspace->currentImage());
  c.dock->show();
  c.dock->raise();
  c.panel->list()->setFocus();
  c.showStatus(QObject::tr("Comparing with %1: M, T, B or N settles the chosen difference (mine, theirs, both, neither)").arg(name));
  return true;
}

void addCompareActions(QMenu* file, const CompareActionsContext& c) {
  auto* open = file->addAction(QObject::tr("Co&mpare With..."));
  open->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_M));
  open->setToolTip(QObject::tr("A second annotation of these images: its differences, settled one key each (M mine, T theirs, B both, N neither)"));
  QObject::connect(open, &QAction::triggered, c.window, [c] {
    const QString start = c.panel->documentPath().isEmpty() ? QString() : QFileInfo(c.panel->documentPath()).absolutePath();
    const QString path = QFileDialog::getOpenFileName(c.window, QObject::tr("Compare With"), start, QObject::tr("Datasets (*.json *.xz *.h5);;All files (*)"));
    if (!path.isEmpty()) openComparison(c, path);
  });
  auto* stop = file->addAction(QObject::tr("Stop Comparing"));
  QObject::connect(stop, &QAction::triggered, c.window, [c] { c.panel->stop(); });
  QObject::connect(c.workspace, &AnnotateWorkspace::imageChanged, c.panel, &ComparePanel::setImage);
  QObject::connect(c.panel, &ComparePanel::comparisonChanged, c.workspace->canvas(), &AnnotationCanvas::setComparison);
  QObject::connect(c.panel->list(), &QListWidget::currentRowChanged, c.window, [c](int row) {
    if (row < 0 || static_cast<size_t>(row) >= c.panel->shown().size()) return;
    const ImageDifference& d = c.panel->shown()[static_cast<size_t>(row)];
    std::vector<int> objects;
    for (int o : {d.mine, d.s, d.o})
      if (o >= 0) objects.push_back(o);
    c.workspace->canvas()->highlight(objects);
  });
}

void addCompareViewActions(QMenu* view, const CompareActionsContext& c) {
  view->addAction(c.dock->toggleViewAction());
  auto* sort = view->addAction(QObject::tr("Sort Images by A&greement"));
  sort->setCheckable(true);
  sort->setToolTip(QObject::tr("With a compared annotation: the images the two agree on least first"));
  QObject::connect(sort, &QAction::toggled, c.window, [c](bool on) { c.workspace->setAnnotateNext(on ? agreementOrder(c.panel->agreement()) : std::vector<int>{}); });
  QObject::connect(c.panel, &ComparePanel::agreementChanged, c.window, [c, sort] {
    const std::vector<double> agreement = c.panel->comparing() ? c.panel->agreement() : std::vector<double>{};
    c.workspace->setAgreement(agreement);
    if (sort->isChecked()) c.workspace->setAnnotateNext(agreementOrder(agreement));
  });
}

}  // namespace ogsgg
