#pragma once
// The predict feature: run a scene graph model on the current image's annotated boxes off the UI
// thread (F5), and show the baseline graph and the OG-SGG graph side by side, the pruned triplets with
// their reasons, R@K / mR@K of both, captions, exports, and a whole-dataset evaluation.

#include <atomic>
#include <map>
#include <memory>
#include <optional>

#include <QFuture>
#include <QWidget>

#include "core/eval/evaluation.h"
#include "core/inspect/image_comparison.h"
#include "core/inspect/loaded_model.h"

class QComboBox;
class QLabel;
class QListWidget;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QTextBrowser;
class QChartView;

namespace ogsgg {

class AnnotationDocument;
class SceneGraphView;

class PredictPanel : public QWidget {
  Q_OBJECT
 public:
  PredictPanel(AnnotationDocument* document, QString weights, QString vectors, QWidget* parent = nullptr);
  ~PredictPanel() override;

  void setImage(int image);
  /** The weights and vectors used until setModel() picks others (loaded on the first prediction). */
  void setDefaultModel(const QString& weights, const QString& vectors) {
    m_weights = weights;
    m_vectors = vectors;
    m_model.reset();
  }
  /** Runs the model on the current image in a worker thread; predicted() follows. */
  void predict();
  bool setModel(const QString& weights, QString* error);
  /** Uses a score file's table for the images it has, instead of a model. */
  bool importScores(const QString& path, QString* error);
  /** Runs the model over every annotated image and evaluates none / constraints / axioms, as `ogsgg evaluate`. */
  void evaluateDataset();
  void cancelEvaluation() { m_cancel->store(true); }
  bool isEvaluating() const { return m_evaluation.isRunning(); }

  void setK(int K);
  void setGraphConstraint(int k);
  void setLevel(PostLevel level);
  const std::optional<ImageComparison>& comparison() const { return m_comparison; }
  SceneGraphView* baselineView() const { return m_baselineView; }
  SceneGraphView* ogsggView() const { return m_ogsggView; }
  QListWidget* prunedList() const { return m_pruned; }
  QTableWidget* metricsTable() const { return m_metrics; }
  QPlainTextEdit* captionsBox() const { return m_captions; }
  QString datasetReport() const { return m_report; }  // Markdown, as `ogsgg evaluate -o report.md`
  QString modelName() const;
  bool exportGraph(bool ogsgg, const QString& path, QString* error) const;  // .dot, .svg or .png
  bool exportTurtle(const QString& path, QString* error) const;
  bool exportScores(const QString& path, QString* error) const;

 signals:
  void predicted(int image);
  void failed(const QString& message);
  void datasetEvaluated();
  void datasetEvaluationCancelled();
  void hoveredPair(int subject, int object);

 private:
  struct EvaluationOutcome {
    QString report, error;
    std::map<std::string, double> recall20;  // level -> R@20 (k = 1)
    bool cancelled = false;
  };
  void refresh();
  void showComparison();
  void showRecallChart(const std::map<std::string, double>& recall20);

  AnnotationDocument* m_document;
  QString m_weights, m_vectors;
  std::shared_ptr<const LoadedModel> m_model;
  std::optional<ScoreSet> m_imported;
  QString m_importedFile;
  std::map<int, ScoreTable> m_scores;  // per image of the document
  int m_image = -1, m_K = 16, m_k = 1;
  PostLevel m_level = PostLevel::Constraints;
  std::optional<ImageComparison> m_comparison;
  QString m_report;
  std::shared_ptr<std::atomic<bool>> m_cancel = std::make_shared<std::atomic<bool>>(false);  // shared with the worker
  QFuture<EvaluationOutcome> m_evaluation;
  QComboBox *m_kCombo, *m_levelCombo;
  QSpinBox* m_gcSpin;
  QLabel *m_status, *m_baselineTitle, *m_ogsggTitle;
  SceneGraphView *m_baselineView, *m_ogsggView;
  QListWidget* m_pruned;
  QTableWidget* m_metrics;
  QPlainTextEdit* m_captions;
  QTextBrowser* m_reportView;
  QProgressBar* m_progress;
  QPushButton* m_cancelButton;
  QChartView* m_chart;
};

}  // namespace ogsgg
