#pragma once
// The Compare panel (File → Compare With…): a second annotation of the same images beside the document, image by
// image. The current image's differences (core/curate/annotation_diff.h) are listed and drawn on the canvas; the
// lead settles the chosen one with a key — M mine, T theirs, B both, N neither — as one undo step each, and it leaves
// the list (settling is part of the image's undo state, so undo brings it back). Every image's agreement (the mean
// of its box F1 and implied-aware triplet F1) goes to the image list, which can sort by it.

#include <map>
#include <memory>
#include <optional>
#include <vector>

#include <QWidget>

#include "core/curate/annotation_diff.h"
#include "widgets/annotate/image_assist.h"

class QLabel;
class QListWidget;
class QPushButton;

namespace ogsgg {

class AnnotationDocument;

class ComparePanel : public QWidget {
  Q_OBJECT
 public:
  explicit ComparePanel(AnnotationDocument* document, QWidget* parent = nullptr);
  ~ComparePanel() override;

  /** Compares the document with `theirs` (named `name`: a file, or an annotator of a Label Studio export). */
  void compareWith(Dataset theirs, const QString& name);
  void stop();
  bool comparing() const { return m_theirs.has_value(); }
  /** The document's dataset file (where Compare With… starts looking). */
  QString documentPath() const;
  QListWidget* list() const { return m_list; }
  /** The current image's differences not yet settled, in the list's order. */
  const std::vector<ImageDifference>& shown() const { return m_shown; }
  /** Per image of the document: its agreement with theirs, or −1 where they have no annotation of it. */
  std::vector<double> agreement() const;
  /** Settles the list's current difference. False when there is none. */
  bool settleCurrent(SettleChoice choice);

 public slots:
  void setImage(int image);

 signals:
  /** Draw this over the canvas. */
  void comparisonChanged(const CanvasComparison& comparison);
  /** Every image's agreement changed (a comparison began, an image was edited). */
  void agreementChanged();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  const SceneGraph* theirImage(int image) const;
  const AnnotationComparison* comparison(int image);
  void rebuild();
  void emitCanvas();

  AnnotationDocument* m_document;
  QLabel* m_status;
  QListWidget* m_list;
  QPushButton *m_mine, *m_theirsButton, *m_both, *m_neither;
  std::optional<Dataset> m_theirs;
  QString m_name;
  std::map<std::string, size_t> m_byId;
  std::unique_ptr<Ontology> m_noOntology;  // compared with when the document has no ontology
  std::unique_ptr<AnnotationComparer> m_comparer;
  const Ontology* m_comparerOntology = nullptr;
  // Per document image: the comparison, and the image revision it was made for.
  std::vector<std::optional<AnnotationComparison>> m_cache;
  std::vector<int> m_cacheRevision;
  std::vector<ImageDifference> m_shown;
  int m_image = -1;
};

}  // namespace ogsgg
