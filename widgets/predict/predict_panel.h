#pragma once
// The predict feature, a shell over its parts: the bar (Predict F5, K, k, post level, status), the runner that
// scores images (PredictionRunner), the comparison of the current image (ComparisonView, filled from core's
// compareImage) and the whole-dataset evaluation (DatasetEvaluationView).

#include <optional>

#include <QWidget>

#include "core/inspect/image_comparison.h"

class QComboBox;
class QLabel;
class QSpinBox;

namespace ogsgg {

class AnnotationDocument;
class ComparisonView;
class DatasetEvaluationView;
class PredictionRunner;

class PredictPanel : public QWidget {
  Q_OBJECT
 public:
  explicit PredictPanel(AnnotationDocument* document, QWidget* parent = nullptr);

  PredictionRunner* runner() const { return m_runner; }
  ComparisonView* view() const { return m_view; }
  DatasetEvaluationView* datasetEvaluation() const { return m_evaluation; }

  void setImage(int image);
  /** Scores the current image (the runner's model, off the UI thread, or its imported scores); predicted() follows. */
  void predict();
  void setK(int K);
  void setGraphConstraint(int k);
  void setLevel(PostLevel level);
  const std::optional<ImageComparison>& comparison() const { return m_comparison; }
  /** The OG-SGG graph of the current image as individuals of the ontology (what `ogsgg inspect` writes as ogsgg.ttl). */
  bool exportTurtle(const QString& path, QString* error) const;

 signals:
  /** The comparison of `image` is shown. */
  void predicted(int image);
  void failed(const QString& message);

 private:
  void refresh();

  AnnotationDocument* m_document;
  PredictionRunner* m_runner;
  ComparisonView* m_view;
  DatasetEvaluationView* m_evaluation;
  int m_image = -1, m_K = 16, m_k = 1;
  PostLevel m_level = PostLevel::Constraints;
  std::optional<ImageComparison> m_comparison;
  QComboBox *m_kCombo, *m_levelCombo;
  QSpinBox* m_gcSpin;
  QLabel* m_status;
};

}  // namespace ogsgg
