#include "widgets/predict/predict_panel.h"


#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QFile>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QGuiApplication>
#include <QClipboard>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPointer>
#include <QPushButton>
#include <QSaveFile>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QTextBrowser>
#include <QValueAxis>
#include <QVBoxLayout>
#include <QtConcurrent>

#include "core/inspect/dataset_evaluation.h"
#include "core/ontology/scene_binding.h"
#include "core/util/text.h"
#include "widgets/annotate/annotation_canvas.h"
#include "widgets/annotate/annotation_document.h"
#include "widgets/predict/scene_graph_view.h"

namespace ogsgg {
namespace {

struct Outcome {
  bool ok = false;
  ScoreTable scores;
  QString error;
};

Outcome predictOne(const LoadedModel& model, const Dataset& vocab, const SceneGraph& image, const std::string& file) {
  auto r = predictImage(model, vocab, image, file);
  if (!r) return {false, {}, QString::fromStdString(r.error().what())};
  return {true, std::move(r).value(), {}};
}

Dataset vocabularyOf(const Dataset& d) {
  Dataset v;
  v.classes = d.classes;
  v.predicates = d.predicates;
  return v;
}



// An imported table (columns named `names`) in the vocabulary's current order: NaN for predicates added since.
ScoreTable byName(const ScoreTable& from, const std::vector<std::string>& names, const Vocabulary& to) {
  auto aligned = alignScores(from, names, to.names(), MissingColumn::NaN);
  return aligned ? std::move(aligned).value() : ScoreTable(from.objects(), to.size());
}

bool writeText(const QString& path, const QByteArray& bytes, QString* error) {
  QSaveFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size() || !f.commit()) {
    if (error) *error = QObject::tr("%1: cannot be written (%2)").arg(path, f.errorString());
    return false;
  }
  return true;
}

}  // namespace

PredictPanel::PredictPanel(AnnotationDocument* document, QString weights, QString vectors, QWidget* parent)
    : QWidget(parent), m_document(document), m_weights(std::move(weights)), m_vectors(std::move(vectors)), m_kCombo(new QComboBox),
      m_levelCombo(new QComboBox), m_gcSpin(new QSpinBox), m_status(new QLabel), m_baselineTitle(new QLabel), m_ogsggTitle(new QLabel),
      m_baselineView(new SceneGraphView), m_ogsggView(new SceneGraphView), m_pruned(new QListWidget), m_metrics(new QTableWidget(4, 3)),
      m_captions(new QPlainTextEdit), m_reportView(new QTextBrowser), m_progress(new QProgressBar), m_cancelButton(new QPushButton(tr("Cancel"))),
      m_chart(new QChartView) {
  auto* predictButton = new QPushButton(tr("Predict (F5)"));
  predictButton->setToolTip(tr("Run the model on this image's annotated boxes (predicate detection)"));
  connect(predictButton, &QPushButton::clicked, this, &PredictPanel::predict);
  for (int K : {16, 20, 50, 100}) m_kCombo->addItem(QStringLiteral("K = %1").arg(K), K);
  m_kCombo->setToolTip(tr("Triplets kept (16 as the paper's figures)"));
  connect(m_kCombo, &QComboBox::currentIndexChanged, this, [this] { setK(m_kCombo->currentData().toInt()); });
  m_gcSpin->setPrefix(tr("k = "));
  m_gcSpin->setRange(1, std::max(1, m_document->dataset().predicates.size()));
  m_gcSpin->setToolTip(tr("Graph constraint: predicates kept per pair (1 … P)"));
  connect(m_gcSpin, &QSpinBox::valueChanged, this, [this](int k) { setGraphConstraint(k); });
  m_levelCombo->addItem(tr("constraints"), static_cast<int>(PostLevel::Constraints));
  m_levelCombo->addItem(tr("axioms"), static_cast<int>(PostLevel::Axioms));
  m_levelCombo->setToolTip(tr("OG-SGG post-processing: C only (the paper's tables) or C and the axioms (its figures)"));
  connect(m_levelCombo, &QComboBox::currentIndexChanged, this, [this] { setLevel(static_cast<PostLevel>(m_levelCombo->currentData().toInt())); });
  auto* evaluate = new QPushButton(tr("Evaluate dataset"));
  evaluate->setToolTip(tr("Predict every annotated image and report R@K / mR@K / zR@K as `ogsgg evaluate`"));
  connect(evaluate, &QPushButton::clicked, this, &PredictPanel::evaluateDataset);
  connect(m_cancelButton, &QPushButton::clicked, this, &PredictPanel::cancelEvaluation);
  m_progress->hide();
  m_cancelButton->hide();
  auto* bar = new QHBoxLayout;
  for (QWidget* w : std::initializer_list<QWidget*>{predictButton, m_kCombo, m_gcSpin, m_levelCombo, m_status}) bar->addWidget(w);
  bar->addStretch(1);
  for (QWidget* w : std::initializer_list<QWidget*>{evaluate, m_progress, m_cancelButton}) bar->addWidget(w);

  auto titled = [](QLabel* title, QWidget* body) {
    auto* box = new QWidget;
    auto* l = new QVBoxLayout(box);
    l->setContentsMargins(2, 2, 2, 2);
    title->setStyleSheet(QStringLiteral("font-weight:bold;"));
    l->addWidget(title);
    l->addWidget(body, 1);
    return box;
  };
  auto* graphs = new QSplitter(Qt::Horizontal);
  graphs->addWidget(titled(m_baselineTitle, m_baselineView));
  graphs->addWidget(titled(m_ogsggTitle, m_ogsggView));
  m_baselineTitle->setWordWrap(true);
  m_ogsggTitle->setWordWrap(true);
  m_baselineTitle->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  m_ogsggTitle->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  graphs->setSizes({1000, 1000});
  m_metrics->setHorizontalHeaderLabels({tr("Baseline"), tr("OG-SGG"), tr("Δ")});
  m_metrics->setVerticalHeaderLabels({tr("R@K, k=1"), tr("R@K, k=P"), tr("mR@K, k=1"), tr("mR@K, k=P")});
  m_metrics->setEditTriggers(QAbstractItemView::NoEditTriggers);
  m_metrics->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  m_captions->setReadOnly(true);
  auto* copy = new QPushButton(tr("Copy captions"));
  connect(copy, &QPushButton::clicked, this, [this] { QGuiApplication::clipboard()->setText(m_captions->toPlainText()); });
  auto* captionBox = new QWidget;
  auto* cl = new QVBoxLayout(captionBox);
  cl->setContentsMargins(0, 0, 0, 0);
  cl->addWidget(m_captions, 1);
  cl->addWidget(copy);
  auto* lower = new QSplitter(Qt::Horizontal);
  lower->addWidget(titled(new QLabel(tr("This image")), m_metrics));
  lower->addWidget(titled(new QLabel(tr("Pruned by the ontology")), m_pruned));
  lower->addWidget(titled(new QLabel(tr("Captions (OG-SGG graph)")), captionBox));
  auto* datasetBox = new QSplitter(Qt::Horizontal);
  datasetBox->addWidget(m_reportView);
  datasetBox->addWidget(m_chart);
  lower->addWidget(titled(new QLabel(tr("Dataset")), datasetBox));
  auto* vertical = new QSplitter(Qt::Vertical);
  vertical->addWidget(graphs);
  vertical->addWidget(lower);
  vertical->setStretchFactor(0, 3);
  vertical->setStretchFactor(1, 2);
  vertical->setSizes({290, 170});
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(bar);
  layout->addWidget(vertical, 1);
  m_chart->setRenderHint(QPainter::Antialiasing);
  m_chart->setMinimumWidth(260);
  connect(m_baselineView, &SceneGraphView::edgeHovered, this, &PredictPanel::hoveredPair);
  connect(m_ogsggView, &SceneGraphView::edgeHovered, this, &PredictPanel::hoveredPair);
  connect(document, &AnnotationDocument::reset, this, [this] {
    m_scores.clear();
    m_gcSpin->setRange(1, std::max(1, m_document->dataset().predicates.size()));
    if (m_image >= m_document->imageCount()) m_image = -1;  // (the workspace's reset sets the image)
    refresh();
  });
  connect(document, &AnnotationDocument::imageEdited, this, [this](int i) {
    m_scores.erase(i);  // the boxes changed: the prediction is stale
    if (i == m_image) refresh();
  });
  refresh();
}

PredictPanel::~PredictPanel() {
  // A running evaluation reads nothing of ours, but its finished() handler would: stop it and wait.
  m_cancel->store(true);
  m_evaluation.waitForFinished();
}

QString PredictPanel::modelName() const {
  if (m_imported) return tr("imported scores");
  return QFileInfo(m_weights).completeBaseName();
}

bool PredictPanel::setModel(const QString& weights, QString* error) {
  auto m = LoadedModel::load(weights.toStdString(), m_vectors.toStdString());
  if (!m) {
    if (error) *error = QString::fromStdString(m.error().what());
    return false;
  }
  m_model = *m;
  m_weights = weights;
  m_imported.reset();
  m_scores.clear();
  refresh();
  return true;
}

bool PredictPanel::importScores(const QString& path, QString* error) {
  auto s = readScores(path.toStdString());
  if (!s) {
    if (error) *error = QString::fromStdString(s.error().what());
    return false;
  }
  // Columns in the document's predicate order now (named ones by name, NaN where the file has none);
  // unnamed columns must already be that many. Named after the document's predicates from here on, so a
  // vocabulary that grows later gets NaN columns for the new predicates.
  const std::vector<std::string> names = m_document->dataset().predicates.names();
  if (auto aligned = alignScores(*s, names, path.toStdString(), MissingColumn::NaN); !aligned) {
    if (error) *error = QString::fromStdString(aligned.error().what());
    return false;
  }
  for (const auto& [id, t] : s->images)
    if (t.predicates() != static_cast<int>(names.size())) {
      if (error)
        *error = tr("%1: image %2 has %3 score columns, but the dataset has %4 predicates")
                     .arg(path, QString::fromStdString(printable(id, 80)))
                     .arg(t.predicates())
                     .arg(names.size());
      return false;
    }
  s->predicates = names;
  m_imported = std::move(s).value();
  m_importedFile = path;
  m_scores.clear();
  refresh();
  return true;
}

void PredictPanel::setImage(int image) {
  m_image = image;
  refresh();
}

void PredictPanel::setK(int K) {
  m_K = K;
  refresh();
}
void PredictPanel::setGraphConstraint(int k) {
  m_k = k;
  refresh();
}
void PredictPanel::setLevel(PostLevel level) {
  m_level = level;
  refresh();
}

void PredictPanel::predict() {
  if (m_image < 0 || m_image >= m_document->imageCount()) {
    emit failed(tr("no image to predict"));
    return;
  }
  const SceneGraph& g = m_document->image(m_image);
  if (m_imported) {
    auto it = m_imported->images.find(g.id);
    if (it == m_imported->images.end() || it->second.rows() != static_cast<int>(g.objects.size() * (g.objects.size() - 1))) {
      emit failed(tr("the score file has no table of the right size for image %1").arg(QString::fromStdString(g.id)));
      return;
    }
    m_scores[m_image] = byName(it->second, m_imported->predicates, m_document->dataset().predicates);
    refresh();
    emit predicted(m_image);
    return;
  }
  if (!m_model) {
    QString error;
    if (!setModel(m_weights, &error)) {
      m_status->setText(error);
      emit failed(error);
      return;
    }
  }
  m_status->setText(tr("predicting…"));
  const int image = m_image;
  auto* watcher = new QFutureWatcher<Outcome>(this);
  connect(watcher, &QFutureWatcher<Outcome>::finished, this, [this, watcher, image] {
    const Outcome out = watcher->result();
    watcher->deleteLater();
    if (!out.ok) {
      m_status->setText(out.error);
      emit failed(out.error);
      return;
    }
    m_scores[image] = out.scores;
    if (image == m_image) refresh();
    emit predicted(image);
  });
  watcher->setFuture(QtConcurrent::run([model = m_model, vocab = vocabularyOf(m_document->dataset()), g, file = m_document->imageFile(image).toStdString()] {
    return predictOne(*model, vocab, g, file);
  }));
}

void PredictPanel::refresh() {
  const QString level = QString::fromLatin1(postLevelName(m_level));
  m_baselineTitle->setText(tr("Baseline: top %1, k = %2, no pruning<br><span style='font-weight:normal'>"
                              "<font color=#2c9a2c>■ annotated</font> <font color=#c0392b>■ not annotated</font> "
                              "<font color=#e67e22>✗ pruned by OG-SGG</font> <font color=#7a7a7a>┅ implied</font></span>")
                               .arg(m_K)
                               .arg(m_k));
  m_ogsggTitle->setText(tr("OG-SGG (%1): top %2, k = %3<br><span style='font-weight:normal'>pruned triplets and their reasons below; "
                           "implied ones dashed, not counted towards K</span>")
                            .arg(level)
                            .arg(m_K)
                            .arg(m_k));
  auto it = m_scores.find(m_image);
  // A table from before the vocabulary changed (an edit elsewhere named a new predicate, or undid one) is stale.
  if (it != m_scores.end() && m_image >= 0 && m_image < m_document->imageCount() &&
      (it->second.predicates() != m_document->dataset().predicates.size() ||
       it->second.objects() != static_cast<int>(m_document->image(m_image).objects.size()))) {
    m_scores.erase(it);
    it = m_scores.end();
  }
  if (it == m_scores.end() || !m_document->ontology() || m_image < 0 || m_image >= m_document->imageCount()) {
    m_comparison.reset();
    m_baselineView->setGraph({});
    m_ogsggView->setGraph({});
    m_pruned->clear();
    m_captions->clear();
    if (m_status->text() != tr("predicting…")) m_status->setText(m_image >= 0 ? tr("Press F5 to run %1 on this image").arg(modelName()) : QString());
    return;
  }
  m_comparison = compareImage(*m_document->ontology(), m_document->dataset(), m_document->image(m_image), it->second, m_K, m_k, m_level);
  m_status->setText(tr("%1 on image %2").arg(modelName(), QString::fromStdString(m_document->image(m_image).id)));
  showComparison();
}

void PredictPanel::showComparison() {
  const Dataset& ds = m_document->dataset();
  const SceneGraph& g = m_document->image(m_image);
  const ImageComparison& c = *m_comparison;
  m_baselineView->setGraph(layoutSceneGraph(drawingOf(ds, g, c.baseline, &c.pruned)));
  m_ogsggView->setGraph(layoutSceneGraph(drawingOf(ds, g, c.ogsgg)));
  m_pruned->clear();
  for (const PrunedTriplet& p : c.pruned) {
    const QString text = QString::fromStdString(prunedLine(ds, g, p));
    m_pruned->addItem(text);
    m_pruned->item(m_pruned->count() - 1)->setToolTip(text);
  }
  const double values[4][2] = {{c.baselineMetrics.recallK1, c.ogsggMetrics.recallK1},
                               {c.baselineMetrics.recallKP, c.ogsggMetrics.recallKP},
                               {c.baselineMetrics.meanRecallK1, c.ogsggMetrics.meanRecallK1},
                               {c.baselineMetrics.meanRecallKP, c.ogsggMetrics.meanRecallKP}};
  for (int r = 0; r < 4; ++r) {
    m_metrics->setItem(r, 0, new QTableWidgetItem(QString::number(values[r][0], 'f', 1)));
    m_metrics->setItem(r, 1, new QTableWidgetItem(QString::number(values[r][1], 'f', 1)));
    const double d = values[r][1] - values[r][0];
    auto* delta = new QTableWidgetItem((d >= 0 ? QStringLiteral("+") : QString()) + QString::number(d, 'f', 1));
    delta->setForeground(d > 0 ? QColor(44, 140, 44) : d < 0 ? QColor(190, 30, 30) : QColor(90, 90, 90));
    m_metrics->setItem(r, 2, delta);
  }
  m_captions->setPlainText(QString::fromStdString(captions(ds, g, c.ogsgg)));
}

void PredictPanel::evaluateDataset() {
  if (!m_document->ontology() || m_document->imageCount() == 0) return;
  if (!m_model && !m_imported) {
    QString error;
    if (!setModel(m_weights, &error)) {
      emit failed(error);
      return;
    }
  }
  if (m_evaluation.isRunning()) return;  // one at a time
  m_cancel = std::make_shared<std::atomic<bool>>(false);
  m_progress->setRange(0, m_document->imageCount());
  m_progress->setValue(0);
  m_progress->show();
  m_cancelButton->show();
  using Evaluated = EvaluationOutcome;
  auto* watcher = new QFutureWatcher<Evaluated>(this);
  connect(watcher, &QFutureWatcher<Evaluated>::finished, this, [this, watcher] {
    const Evaluated e = watcher->result();
    watcher->deleteLater();
    m_progress->hide();
    m_cancelButton->hide();
    if (e.cancelled) {
      m_status->setText(tr("Dataset evaluation cancelled"));
      emit datasetEvaluationCancelled();
      return;
    }
    if (!e.error.isEmpty()) {
      emit failed(e.error);
      return;
    }
    m_report = e.report;
    m_reportView->setMarkdown(e.report);
    showRecallChart(e.recall20);
    emit datasetEvaluated();
  });
  // The worker owns copies of what it reads, and reports through a queued call on the progress bar;
  // the destructor cancels it and waits for it, so it never outlives the panel.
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
  m_evaluation = QtConcurrent::run([dataset = m_document->dataset(), onto = m_document->ontologyPtr(), images = m_document->imagesDir().toStdString(),
                                    model = m_model, imported = m_imported, importedFile = m_importedFile.toStdString(),
                                    variant = modelName().toStdString(), run] {
    Evaluated out;
    auto report = imported ? evaluateScoresOn(dataset, *onto, *imported, importedFile, variant, run)
                           : evaluateModelOn(dataset, *onto, *model, images, variant, run);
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

void PredictPanel::showRecallChart(const std::map<std::string, double>& recall20) {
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
  chart->setTitle(tr("%1 on %2 images").arg(modelName()).arg(m_document->imageCount()));
  auto* x = new QBarCategoryAxis;
  x->append(levels);
  auto* y = new QValueAxis;
  y->setRange(0, 100);
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  series->attachAxis(x);
  series->attachAxis(y);
  chart->legend()->hide();
  m_chart->setChart(chart);
}

bool PredictPanel::exportGraph(bool ogsgg, const QString& path, QString* error) const {
  const SceneGraphView* view = ogsgg ? m_ogsggView : m_baselineView;
  const QString ext = QFileInfo(path).suffix().toLower();
  if (ext == QStringLiteral("dot")) return writeText(path, QByteArray::fromStdString(view->graph().dot), error);
  if (ext == QStringLiteral("svg")) return writeText(path, QByteArray::fromStdString(view->graph().svg), error);
  if (ext == QStringLiteral("png")) {
    if (view->toImage().save(path)) return true;
    if (error) *error = tr("%1: cannot be written").arg(path);
    return false;
  }
  if (error) *error = tr("%1: export as .dot, .svg or .png").arg(path);
  return false;
}

bool PredictPanel::exportTurtle(const QString& path, QString* error) const {
  if (!m_comparison || !m_document->ontology()) {
    if (error) *error = tr("predict first (F5)");
    return false;
  }
  return writeText(path, QByteArray::fromStdString(sceneTurtle(*m_document->ontology(), m_document->dataset(), m_document->image(m_image), m_comparison->ogsgg)),
                   error);
}

bool PredictPanel::exportScores(const QString& path, QString* error) const {
  ScoreSet set;
  set.predicates = m_document->dataset().predicates.names();
  for (const auto& [i, t] : m_scores) set.images[m_document->image(i).id] = t;
  if (auto s = writeScores(set, path.toStdString()); !s) {
    if (error) *error = QString::fromStdString(s.error().what());
    return false;
  }
  return true;
}

}  // namespace ogsgg
