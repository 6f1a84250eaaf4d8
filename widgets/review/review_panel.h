#pragma once
// The Review panel: the review queue of the document (likely annotation errors, best first), filtered by kind and
// image. A click (or the arrow keys) shows the finding's image with its objects highlighted; A or Enter applies the fix
// it suggests as one undo step; X or Delete dismisses it, and a dismissed finding stays away on later refreshes and
// when the dataset is opened again (DATASET.dismissed.json beside it, core/curate/dismissed_findings.h; `ogsgg review
// --dismissed` reads the same file). The review runs off the UI thread (ReviewRunner) and again, after a pause, when
// the annotation is edited.

#include <memory>
#include <vector>

#include <QSet>
#include <QString>
#include <QTimer>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QTableView;

namespace ogsgg {

class AnnotationDocument;
class PredictionRunner;
class ReviewRunner;
class ReviewTableModel;
class DismissedFindings;
struct Finding;

class ReviewPanel : public QWidget {
  Q_OBJECT
 public:
  ReviewPanel(AnnotationDocument* document, PredictionRunner* predictions, QWidget* parent = nullptr);
  ~ReviewPanel() override;

  ReviewRunner* runner() const { return m_runner; }
  QTableView* table() const { return m_table; }
  /** Runs the review now. */
  void refresh();
  /** The findings shown (after the filters and the dismissed ones), best first. */
  std::vector<const Finding*> shown() const;
  /** -1: every kind; else a FindingKind. */
  void setKindFilter(int kind);
  /** Only the findings of this image (-1: every image). */
  void setImageFilter(int image);
  /** The current row's finding: applied (one undo step) or dismissed. False when there is none or it no longer fits. */
  bool applyCurrent(QString* why = nullptr);
  bool dismissCurrent();
  /** Re-review after an edit, this long after the last one (ms); 0: not at all. */
  void setRefreshDelay(int ms) { m_refreshDelay = ms; }

 signals:
  /** A finding was chosen: show its image and highlight its objects. */
  void showFinding(int image, const std::vector<int>& objects);
  /** The images ranked to annotate next are known (ReviewRunner::annotateNext). */
  void annotateNextReady();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void rebuild();
  void chooseRow(int row);
  /** The dataset's dismissals from beside it (none if it has no file yet); a file that cannot be read is said. */
  void loadDismissed();
  bool hidden(const Finding& f) const;

  AnnotationDocument* m_document;
  ReviewRunner* m_runner;
  ReviewTableModel* m_model;
  QTableView* m_table;
  QComboBox* m_kinds;
  QCheckBox* m_thisImage;
  QLabel* m_status;
  QPushButton *m_apply, *m_dismiss, *m_run;
  std::unique_ptr<DismissedFindings> m_dismissed;
  QSet<QString> m_applied;  // fixed findings, hidden until the next review says what is left (DismissedFindings keys)
  QTimer m_refreshTimer;
  int m_refreshDelay = 1500;
  int m_kind = -1, m_image = -1, m_currentImage = -1;
};

}  // namespace ogsgg
