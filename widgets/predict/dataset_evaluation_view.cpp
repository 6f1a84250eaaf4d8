#include "widgets/predict/dataset_evaluation_view.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSplitter>
#include <QTextBrowser>
#include <QValueAxis>
#include <QVBoxLayout>
#include <QtConcurrent>

#include "core/inspect/dataset_evaluation.h"
#include "widgets/annotate/annotation_document.h"
#include "widgets/predict/prediction_runner.h"

namespace ogsgg {

DatasetEvaluationView::DatasetEvaluationView(AnnotationDocument* document, PredictionRunner* runner, QWidget* parent)
    : QWidget(parent), m_document(document), m_runner(runner), m_reportView(new QTextBrowser), m_chart(new QChartView),
      m_progress(new QProgressBar), m_start(new QPushButton(tr("Evaluate dataset"))), m_cancelButton(new QPushButton(tr("Cancel"))) {
  m_start->setToolTip(tr("Predict every annotated image and report R@K / mR@K / zR@K as `ogsgg evaluate`"));
  connect(m_start, &QPushButton::clicked, this, &DatasetEvaluationView::evaluate);
  connect(m_cancelButton, &QPushButton::clicked, this, &DatasetEvaluationView::cancel);
  m_progress->hide();
  m_cancelButton->hide();
  auto* bar = new QHBoxLayout;
  bar->addWidget(m_start);
  bar->addWidget(m_progress, 1);
  bar->addWidget(m_cancelButton);
  bar->addStretch();
  // The report's tables take the room they need; the chart beside them is wide enough for its level names.
  auto* results = new QSplitter(Qt::Horizontal);
  results->addWidget(m_reportView);
  results->addWidget(m_chart);
  results->setStretchFactor(0, 3);
  results->setStretchFactor(1, 1);
  results->setChildrenCollapsible(false);
  m_reportView->setMinimumWidth(520);
  m_reportView->setLineWrapMode(QTextEdit::NoWrap);  // a wide table scrolls instead of being squeezed
  m_chart->setRenderHint(QPainter::Antialiasing);
  m_chart->setMinimumWidth(340);
  m_reportView->setObjectName(QStringLiteral("evaluationReport"));
  m_chart->setObjectName(QStringLiteral("evaluationChart"));
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addLayout(bar);
  layout->addWidget(results, 1);
}

DatasetEvaluationView::~DatasetEvaluationView() {
  // The worker reads only its own copies, but its finished() handler would touch us: stop it and wait.
  m_cancel->store(true);
  m_evaluation.waitForFinished();
}

void DatasetEvaluationView::evaluate() {
  if (!m_document->ontology() || m_document->imageCount() == 0 || m_evaluation.isRunning()) return;
  // The model is loaded in the worker if the runner has none yet: never on the UI thread.
  const std::shared_ptr<const LoadedModel> model = m_runner->imported() ? nullptr : m_runner->loadedModel();
  m_cancel = std::make_shared<std::atomic<bool>>(false);  // a cancel before this run does not stop it
  m_variant = m_runner->modelName();
  m_progress->setRange(0, m_document->imageCount());
  m_progress->setValue(0);
  m_progress->show();
  m_cancelButton->show();
  m_start->setEnabled(false);
  // Progress arrives through a queued call on the progress bar, dropped if the bar is gone.
  QPointer<QProgressBar> bar = m_progress;
  const RunOptions run{0, [bar, cancel = m_cancel](size_t done, size_t total) {
                         if (bar)
                           QMetaObject::invokeMethod(bar, [bar, done, total] {
                             if (!bar) return;
                             bar->setRange(0, static_cast<int>(total));
                             bar->setValue(static_cast<int>(done));
                           }, Qt::QueuedConnection);
                         return !cancel->load();
                       }};
  auto* watcher = new QFutureWatcher<Outcome>(this);
  connect(watcher, &QFutureWatcher<Outcome>::finished, this, [this, watcher] {
    const Outcome outcome = watcher->result();
    watcher->deleteLater();
    finish(outcome);
  });
  m_evaluation = QtConcurrent::run([dataset = m_document->dataset(), onto = m_document->ontologyPtr(), images = m_document->imagesDir().toStdString(),
                                    model, weights = m_runner->weightsPath().toStdString(), vectors = m_runner->vectorsPath().toStdString(),
                                    imported = m_runner->imported(), importedFile = m_runner->importedFile().toStdString(),
                                    variant = m_variant.toStdString(), run, semantics = m_document->semantics()] {
    Outcome out;
    std::shared_ptr<const LoadedModel> net = model;
    if (!imported && !net) {
      auto loaded = LoadedModel::load(weights, vectors);
      if (!loaded) {
        out.error = QString::fromStdString(loaded.error().what());
        return out;
      }
      net = *loaded;
    }
    auto report = imported ? evaluateScoresOn(dataset, *onto, *imported, importedFile, variant, run, semantics)
                           : evaluateModelOn(dataset, *onto, *net, images, variant, run, semantics);
    if (!report) {
      out.cancelled = report.error().cancelled;
      out.error = QString::fromStdString(report.error().what());
      return out;
    }
    out.report = QString::fromStdString(formatReport(*report, ReportFormat::Markdown));
    for (const EvaluationRow& row : report->rows) out.recall20[postLevelName(row.level)] = 100.0 * row.values.at(1).at(20).recall;
    return out;
  });
  watcher->setFuture(m_evaluation);
}

void DatasetEvaluationView::finish(const Outcome& outcome) {
  m_progress->hide();
  m_cancelButton->hide();
  m_start->setEnabled(true);
  if (outcome.cancelled) {
    // A cancelled run leaves no result: the last report is of another state of the dataset, so it goes.
    m_report.clear();
    m_reportView->setMarkdown(tr("**Evaluation cancelled.** Press *Evaluate dataset* to run it again."));
    replaceChart(new QChart);
    emit cancelled();
    return;
  }
  if (!outcome.error.isEmpty()) {
    emit failed(outcome.error);
    return;
  }
  m_report = outcome.report;
  m_reportView->setMarkdown(outcome.report);
  showRecallChart(outcome.recall20, tr("%1 on %2 images").arg(m_variant).arg(m_document->imageCount()));
  emit evaluated();
}

void DatasetEvaluationView::replaceChart(QChart* chart) {
  // QChartView takes the new chart and lets go of the old one without deleting it.
  QChart* old = m_chart->chart();
  m_chart->setChart(chart);
  delete old;
}

void DatasetEvaluationView::showRecallChart(const std::map<std::string, double>& recall20, const QString& title) {
  auto* set = new QBarSet(tr("R@20, k = 1"));
  QStringList levels;
  for (const auto& [level, value] : recall20) {
    levels << QString::fromStdString(level);
    *set << value;
  }
  auto* series = new QBarSeries;
  series->append(set);
  auto* chart = new QChart;
  chart->addSeries(series);
  chart->setTitle(title);
  auto* x = new QBarCategoryAxis;
  x->append(levels);
  auto* y = new QValueAxis;
  y->setRange(0, 100);
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  series->attachAxis(x);
  series->attachAxis(y);
  chart->legend()->hide();
  x->setLabelsAngle(-30);  // "constraints" and "axioms" whole, not "…"
  QFont small = x->labelsFont();
  small.setPointSizeF(8);
  x->setLabelsFont(small);
  chart->setMargins(QMargins(4, 4, 4, 4));
  replaceChart(chart);
}

}  // namespace ogsgg
