#include "widgets/predict/predict_panel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "core/util/atomic_file.h"
#include "widgets/annotate/annotation_document.h"
#include "widgets/predict/comparison_view.h"
#include "widgets/predict/dataset_evaluation_view.h"
#include "widgets/predict/prediction_runner.h"

namespace ogsgg {

PredictPanel::PredictPanel(AnnotationDocument* document, QWidget* parent)
    : QWidget(parent), m_document(document), m_runner(new PredictionRunner(document, this)), m_view(new ComparisonView),
      m_evaluation(new DatasetEvaluationView(document, m_runner)), m_kCombo(new QComboBox), m_levelCombo(new QComboBox), m_gcSpin(new QSpinBox),
      m_status(new QLabel) {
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
  auto* bar = new QHBoxLayout;
  for (QWidget* w : std::initializer_list<QWidget*>{predictButton, m_kCombo, m_gcSpin, m_levelCombo}) bar->addWidget(w);
  bar->addWidget(m_status, 1);
  m_view->addPane(tr("Dataset"), m_evaluation);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  layout->addLayout(bar);
  layout->addWidget(m_view, 1);

  connect(m_runner, &PredictionRunner::changed, this, [this](int image) {
    if (image < 0 || image == m_image) refresh();
  });
  connect(m_runner, &PredictionRunner::predicted, this, [this](int image) {
    refresh();  // (for another image: the status no longer says "predicting")
    if (image == m_image) emit predicted(image);
  });
  connect(m_runner, &PredictionRunner::failed, this, [this](const QString& message) {
    m_status->setText(message);
    emit failed(message);
  });
  connect(m_evaluation, &DatasetEvaluationView::failed, this, &PredictPanel::failed);
  connect(m_evaluation, &DatasetEvaluationView::cancelled, this, [this] { m_status->setText(tr("Dataset evaluation cancelled")); });
  connect(document, &AnnotationDocument::semanticsChanged, this, &PredictPanel::refresh);
  connect(document, &AnnotationDocument::reset, this, [this] {
    m_gcSpin->setRange(1, std::max(1, m_document->dataset().predicates.size()));
    if (m_image >= m_document->imageCount()) m_image = -1;  // (the workspace's reset sets the image)
    refresh();
  });
  refresh();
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
  m_status->setText(tr("predicting…"));
  m_runner->predict(m_image);
}

void PredictPanel::refresh() {
  m_view->setSettings(m_K, m_k, m_level);
  const bool valid = m_image >= 0 && m_image < m_document->imageCount();
  // A model's own output: the graphs are drawn on its boxes and classes, not the annotated ones.
  if (const SceneGraph* detected = valid && m_document->ontology() ? m_runner->predictedImage(m_image) : nullptr) {
    const PredictionsWithBoxes& p = *m_runner->predictions();
    const ScoreTable& table = p.scores.images.at(detected->id);
    if (table.predicates() == m_document->dataset().predicates.size()) {
      m_comparison = compareImage(*m_document->ontology(), p.detections, *detected, table, m_K, m_k, m_level, m_document->semantics());
      m_status->setText(tr("%1 on image %2 (its own %3 boxes)").arg(m_runner->modelName(), QString::fromStdString(detected->id)).arg(detected->objects.size()));
      m_view->showComparison(p.detections, *detected, *m_comparison);
      return;
    }
    m_status->setText(tr("The predictions were read for another list of predicates: import them again"));
  }
  const ScoreTable* scores = valid ? m_runner->scores(m_image) : nullptr;
  if (!scores || !m_document->ontology()) {
    m_comparison.reset();
    m_view->clear();
    if (!m_runner->isPredicting()) m_status->setText(valid ? tr("Press F5 to run %1 on this image").arg(m_runner->modelName()) : QString());
    return;
  }
  const SceneGraph& g = m_document->image(m_image);
  m_comparison = compareImage(*m_document->ontology(), m_document->dataset(), g, *scores, m_K, m_k, m_level, m_document->semantics());
  m_status->setText(tr("%1 on image %2").arg(m_runner->modelName(), QString::fromStdString(g.id)));
  m_view->showComparison(m_document->dataset(), g, *m_comparison);
}

bool PredictPanel::exportTurtle(const QString& path, QString* error) const {
  if (!m_comparison || !m_document->ontology()) {
    if (error) *error = tr("predict first (F5)");
    return false;
  }
  const std::string turtle = sceneTurtle(*m_document->ontology(), m_document->dataset(), m_document->image(m_image), m_comparison->ogsgg);
  if (auto s = writeFileAtomic(path.toStdString(), turtle); !s) {
    if (error) *error = QString::fromStdString(s.error().what());
    return false;
  }
  return true;
}

}  // namespace ogsgg
