#include "widgets/predict/comparison_view.h"

#include <QClipboard>
#include <QGuiApplication>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include "widgets/predict/scene_graph_view.h"

namespace ogsgg {
namespace {

QWidget* titled(QLabel* title, QWidget* body) {
  auto* box = new QWidget;
  auto* l = new QVBoxLayout(box);
  l->setContentsMargins(2, 2, 2, 2);
  title->setStyleSheet(QStringLiteral("font-weight:bold;"));
  l->addWidget(title);
  l->addWidget(body, 1);
  return box;
}

}  // namespace

ComparisonView::ComparisonView(QWidget* parent)
    : QWidget(parent), m_baselineTitle(new QLabel), m_ogsggTitle(new QLabel), m_baselineView(new SceneGraphView), m_ogsggView(new SceneGraphView),
      m_pruned(new QListWidget), m_metrics(new QTableWidget(4, 3)), m_captions(new QPlainTextEdit), m_lower(new QSplitter(Qt::Horizontal)) {
  auto* graphs = new QSplitter(Qt::Horizontal);
  graphs->addWidget(titled(m_baselineTitle, m_baselineView));
  graphs->addWidget(titled(m_ogsggTitle, m_ogsggView));
  for (QLabel* title : {m_baselineTitle, m_ogsggTitle}) {
    title->setWordWrap(true);
    title->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
  }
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
  m_lower->addWidget(titled(new QLabel(tr("This image")), m_metrics));
  m_lower->addWidget(titled(new QLabel(tr("Pruned by the ontology")), m_pruned));
  m_lower->addWidget(titled(new QLabel(tr("Captions (OG-SGG graph)")), captionBox));
  auto* vertical = new QSplitter(Qt::Vertical);
  vertical->addWidget(graphs);
  vertical->addWidget(m_lower);
  vertical->setStretchFactor(0, 3);
  vertical->setStretchFactor(1, 2);
  vertical->setSizes({290, 170});
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(vertical);
  connect(m_baselineView, &SceneGraphView::edgeHovered, this, &ComparisonView::hoveredPair);
  connect(m_ogsggView, &SceneGraphView::edgeHovered, this, &ComparisonView::hoveredPair);
}

void ComparisonView::addPane(const QString& title, QWidget* pane) { m_lower->addWidget(titled(new QLabel(title), pane)); }

void ComparisonView::setSettings(int K, int k, PostLevel level) {
  m_baselineTitle->setText(tr("Baseline: top %1, k = %2, no pruning<br><span style='font-weight:normal'>"
                              "<font color=#2c9a2c>■ annotated</font> <font color=#c0392b>■ not annotated</font> "
                              "<font color=#e67e22>✗ pruned by OG-SGG</font> <font color=#7a7a7a>┅ implied</font></span>")
                               .arg(K)
                               .arg(k));
  m_ogsggTitle->setText(tr("OG-SGG (%1): top %2, k = %3<br><span style='font-weight:normal'>pruned triplets and their reasons below; "
                           "implied ones dashed, not counted towards K</span>")
                            .arg(QString::fromLatin1(postLevelName(level)))
                            .arg(K)
                            .arg(k));
}

void ComparisonView::clear() {
  m_baselineView->setGraph({});
  m_ogsggView->setGraph({});
  m_pruned->clear();
  m_metrics->clearContents();
  m_captions->clear();
}

void ComparisonView::showComparison(const Dataset& dataset, const SceneGraph& image, const ImageComparison& c) {
  ComparisonLayouts layouts = layoutComparison(dataset, image, c);
  m_baselineView->setGraph(std::move(layouts.baseline));
  m_ogsggView->setGraph(std::move(layouts.ogsgg));
  m_pruned->clear();
  for (const PrunedTriplet& p : c.pruned) {
    const QString text = QString::fromStdString(prunedLine(dataset, image, p));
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
  m_captions->setPlainText(QString::fromStdString(captions(dataset, image, c.ogsgg)));
}

}  // namespace ogsgg
