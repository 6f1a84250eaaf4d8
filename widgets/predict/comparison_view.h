#pragma once
// One image's comparison as the predict view shows it: the baseline graph and the OG-SGG graph side by
// side, and below them the image's R@K / mR@K of both, the triplets the ontology pruned with their reasons,
// and the captions of the OG-SGG graph. Shows what core/inspect's compareImage computed; computes nothing.

#include <QWidget>

#include "core/eval/post_processor.h"
#include "core/inspect/image_comparison.h"

class QLabel;
class QListWidget;
class QPlainTextEdit;
class QSplitter;
class QTableWidget;

namespace ogsgg {

class SceneGraphView;

class ComparisonView : public QWidget {
  Q_OBJECT
 public:
  explicit ComparisonView(QWidget* parent = nullptr);

  /** The settings the graphs were (or will be) made with, for their titles. */
  void setSettings(int K, int k, PostLevel level);
  void showComparison(const Dataset& dataset, const SceneGraph& image, const ImageComparison& comparison);
  void clear();
  /** Adds a titled pane beside the image's details (the predict panel puts the dataset evaluation there). */
  void addPane(const QString& title, QWidget* pane);

  SceneGraphView* baselineView() const { return m_baselineView; }
  SceneGraphView* ogsggView() const { return m_ogsggView; }
  QListWidget* prunedList() const { return m_pruned; }
  QTableWidget* metricsTable() const { return m_metrics; }
  QPlainTextEdit* captionsBox() const { return m_captions; }

 signals:
  void hoveredPair(int subject, int object);

 private:
  QLabel *m_baselineTitle, *m_ogsggTitle;
  SceneGraphView *m_baselineView, *m_ogsggView;
  QListWidget* m_pruned;
  QTableWidget* m_metrics;
  QPlainTextEdit* m_captions;
  QSplitter* m_lower;
};

}  // namespace ogsgg
