#pragma once
// The studio's "Evaluate dataset": core's evaluateModelOn / evaluateScoresOn (what `ogsgg evaluate` runs)
// over every annotated image, off the UI thread, with progress and Cancel; the report as Markdown and
// R@20 of each post level as a bar chart. The destructor cancels a running evaluation and waits for it,
// so no worker outlives what it reports to.

#include <atomic>
#include <map>
#include <memory>
#include <string>

#include <QFuture>
#include <QWidget>

class QChart;
class QChartView;
class QProgressBar;
class QPushButton;
class QTextBrowser;

namespace ogsgg {

class AnnotationDocument;
class PredictionRunner;

class DatasetEvaluationView : public QWidget {
  Q_OBJECT
 public:
  DatasetEvaluationView(AnnotationDocument* document, PredictionRunner* runner, QWidget* parent = nullptr);
  ~DatasetEvaluationView() override;

  /** Starts an evaluation with the runner's model or imported scores; one at a time. */
  void evaluate();
  void cancel() { m_cancel->store(true); }
  bool isRunning() const { return m_evaluation.isRunning(); }
  QString report() const { return m_report; }  // Markdown, as `ogsgg evaluate -o report.md`
  QTextBrowser* reportView() const { return m_reportView; }
  QChartView* chartView() const { return m_chart; }

 signals:
  void evaluated();
  void cancelled();
  void failed(const QString& message);

 private:
  struct Outcome {
    QString report, error;
    std::map<std::string, double> recall20;  // level -> R@20 (k = 1)
    bool cancelled = false;
  };
  void finish(const Outcome& outcome);
  void showRecallChart(const std::map<std::string, double>& recall20, const QString& title);
  void replaceChart(QChart* chart);

  AnnotationDocument* m_document;
  PredictionRunner* m_runner;
  QString m_report, m_variant;
  std::shared_ptr<std::atomic<bool>> m_cancel = std::make_shared<std::atomic<bool>>(false);  // shared with the worker
  QFuture<Outcome> m_evaluation;
  QTextBrowser* m_reportView;
  QChartView* m_chart;
  QProgressBar* m_progress;
  QPushButton *m_start, *m_cancelButton;
};

}  // namespace ogsgg
