#pragma once
// File → Import Predictions: a model's own output (Scene-Graph-Benchmark's custom_prediction.json) with its data
// info file and, where the model's names are not the dataset's, a predicate map and a class map (the TOML forms of
// `ogsgg evaluate --predicate-map / --class-map`). Says which of the model's predicates the dataset lacks as soon as
// the info file is known, so the user sees a map is needed before importing.

#include <QDialog>

#include "core/pipeline/model_predictions.h"
#include "core/scene/vocabulary.h"

class QLabel;
class QLineEdit;
class QPushButton;

namespace ogsgg {

class ImportPredictionsDialog : public QDialog {
  Q_OBJECT
 public:
  ImportPredictionsDialog(const Vocabulary& datasetPredicates, QWidget* parent = nullptr);

  ModelPredictionsSource source() const;
  /** The line under the fields: what the info file's predicates have that the dataset lacks. */
  QString hint() const;

 private:
  void refreshHint();

  Vocabulary m_predicates;
  QLineEdit *m_predictions, *m_info, *m_predicateMap, *m_classMap, *m_mapName;
  QLabel* m_hint;
  QPushButton* m_ok;
};

}  // namespace ogsgg
