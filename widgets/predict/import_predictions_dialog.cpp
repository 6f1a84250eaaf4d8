#include "widgets/predict/import_predictions_dialog.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>

#include "core/scores/sgb_predictions.h"

namespace ogsgg {

namespace {

// A path field with a Browse… button that opens a file dialog of `filter`.
QWidget* pathRow(QLineEdit* edit, const QString& title, const QString& filter, QWidget* parent) {
  auto* row = new QWidget(parent);
  auto* layout = new QHBoxLayout(row);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* browse = new QPushButton(QObject::tr("Browse..."), row);
  layout->addWidget(edit, 1);
  layout->addWidget(browse);
  QObject::connect(browse, &QPushButton::clicked, parent, [edit, title, filter, parent] {
    const QString p = QFileDialog::getOpenFileName(parent, title, QFileInfo(edit->text()).absolutePath(), filter);
    if (!p.isEmpty()) edit->setText(p);
  });
  return row;
}

}  // namespace

ImportPredictionsDialog::ImportPredictionsDialog(const Vocabulary& datasetPredicates, QWidget* parent)
    : QDialog(parent), m_predicates(datasetPredicates) {
  setObjectName(QStringLiteral("importPredictionsDialog"));
  setWindowTitle(tr("Import Predictions"));
  m_predictions = new QLineEdit(this);
  m_predictions->setObjectName(QStringLiteral("predictionsPath"));
  m_info = new QLineEdit(this);
  m_info->setObjectName(QStringLiteral("infoPath"));
  m_info->setPlaceholderText(tr("custom_data_info.json beside the predictions"));
  m_predicateMap = new QLineEdit(this);
  m_predicateMap->setObjectName(QStringLiteral("predicateMapPath"));
  m_predicateMap->setPlaceholderText(tr("none: the model's predicates by name"));
  m_classMap = new QLineEdit(this);
  m_classMap->setObjectName(QStringLiteral("classMapPath"));
  m_classMap->setPlaceholderText(tr("none: the model's classes by name"));
  m_mapName = new QLineEdit(QStringLiteral("teresa"), this);
  m_mapName->setObjectName(QStringLiteral("mapName"));
  m_mapName->setToolTip(tr("The maps' tables: [<name>.predicate_map] and [<name>.class_map]"));
  m_hint = new QLabel(this);
  m_hint->setObjectName(QStringLiteral("importHint"));
  m_hint->setWordWrap(true);
  auto* form = new QFormLayout;
  const QString json = tr("JSON (*.json)"), toml = tr("TOML (*.toml)");
  form->addRow(tr("&Predictions:"), pathRow(m_predictions, tr("custom_prediction.json"), json, this));
  form->addRow(tr("Data &info:"), pathRow(m_info, tr("custom_data_info.json"), json, this));
  form->addRow(tr("Predicate &map:"), pathRow(m_predicateMap, tr("Predicate map"), toml, this));
  form->addRow(tr("&Class map:"), pathRow(m_classMap, tr("Class map"), toml, this));
  form->addRow(tr("Map &name:"), m_mapName);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  m_ok = buttons->button(QDialogButtonBox::Ok);
  m_ok->setText(tr("Import"));
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(form);
  layout->addWidget(m_hint);
  layout->addWidget(buttons);
  for (QLineEdit* e : {m_predictions, m_info, m_predicateMap}) connect(e, &QLineEdit::textChanged, this, &ImportPredictionsDialog::refreshHint);
  resize(640, sizeHint().height());
  refreshHint();
}

ModelPredictionsSource ImportPredictionsDialog::source() const {
  ModelPredictionsSource s;
  s.predictions = m_predictions->text().trimmed().toStdString();
  s.info = m_info->text().trimmed().toStdString();
  s.predicateMap = m_predicateMap->text().trimmed().toStdString();
  s.classMap = m_classMap->text().trimmed().toStdString();
  const QString name = m_mapName->text().trimmed();
  s.mapName = name.isEmpty() ? std::string("teresa") : name.toStdString();
  return s;
}

QString ImportPredictionsDialog::hint() const { return m_hint->text(); }

void ImportPredictionsDialog::refreshHint() {
  const ModelPredictionsSource s = source();
  m_ok->setEnabled(!s.predictions.empty());
  if (s.predictions.empty()) {
    m_hint->setText(tr("Choose the model's custom_prediction.json."));
    return;
  }
  // Only the small info file is read here; the predictions are read on Import.
  auto names = readSgbPredicateNames(s.info.empty() ? predictionInfoPathFor(s.predictions) : s.info);
  if (!names) {
    m_hint->setText(QString::fromStdString(names.error().what()));
    return;
  }
  QStringList missing;
  for (const std::string& n : *names)
    if (!m_predicates.find(n)) missing << QString::fromStdString(n);
  if (missing.isEmpty())
    m_hint->setText(tr("The model's %n predicate(s) are all the dataset's.", "", static_cast<int>(names->size())));
  else if (s.predicateMap.empty())
    m_hint->setText(tr("Not the dataset's predicates: %1. Without a predicate map they are not ranked.").arg(missing.join(QStringLiteral(", "))));
  else
    m_hint->setText(tr("Not the dataset's predicates: %1; the predicate map says which they stand for.").arg(missing.join(QStringLiteral(", "))));
}

}  // namespace ogsgg
