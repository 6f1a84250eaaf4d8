#pragma once
// The annotation document: one dataset being annotated against one ontology. Every edit goes through
// a QUndoCommand on its QUndoStack (each command holds the edited image before and after); every edit
// re-validates that image with the Reasoner. Saves are atomic; an autosave side file is written a
// moment after edits and on image change, and offered on the next open when it is newer.

#include <memory>
#include <vector>

#include <QObject>
#include <QString>
#include <QTimer>
#include <QUndoStack>

#include "core/ontology/ontology.h"
#include "core/ontology/pair_predicates.h"
#include "core/curate/review.h"
#include "core/ontology/reasoner.h"
#include "core/scene/dataset.h"
#include "widgets/annotate/edit_command.h"
#include "core/curate/annotation_diff.h"
#include "widgets/annotate/image_assist.h"

namespace ogsgg {

class AnnotationDocument : public QObject {
  Q_OBJECT
 public:
  explicit AnnotationDocument(QObject* parent = nullptr);
  ~AnnotationDocument() override;

  /** An og-sgg JSON (or any readable) dataset; images are looked up in imagesDir by id. */
  /** `annotator`: whose annotations of a Label Studio export with several ("" when it has one). */
  bool open(const QString& datasetPath, const QString& imagesDir, QString* error, bool useAutosave = false, const QString& annotator = {});
  /** Who edits: each image they edit records the name and the time (SceneGraph::provenance, part of the edit's undo
      step); empty: nothing recorded. */
  void setAnnotator(const QString& name) { m_annotator = name; }
  const QString& annotator() const { return m_annotator; }
  /** A new dataset of every readable image in a folder, in natural order (no annotations yet); it saves to
   *  <folder>/annotations.json. Files that cannot be read as images are left out, each listed in `skipped`
   *  with the reason; false only when no image is left. */
  bool openImageFolder(const QString& dir, QString* error, QStringList* skipped = nullptr);
  void setOntology(std::shared_ptr<const Ontology> ontology);
  /** Which axioms validate, prune and reason (the ontology view's setting): revalidates every image when it changes. */
  void setSemantics(Semantics semantics);
  Semantics semantics() const { return m_semantics; }

  const Dataset& dataset() const { return m_dataset; }
  int imageCount() const { return static_cast<int>(m_dataset.images.size()); }
  const SceneGraph& image(int i) const { return m_dataset.images.at(static_cast<size_t>(i)); }
  QString imageFile(int i) const;
  /** How many images have no file in the images folder (the canvas shows a stand-in for them). */
  int missingImageFiles() const;
  /** Counts every change of image i (edits, undo, redo); with generation() it tells a result computed from
   *  an older state of the image (a prediction that comes back late) from a current one. */
  int revision(int i) const { return i >= 0 && static_cast<size_t>(i) < m_revisions.size() ? m_revisions[static_cast<size_t>(i)] : 0; }
  /** Counts new datasets and ontologies (reset()). */
  int generation() const { return m_generation; }
  QString datasetPath() const { return m_path; }
  /** The format Save writes ("ogsgg-json", "sgg-coco"; "" when the dataset came from one Save does not write). */
  const std::string& saveFormat() const { return m_format; }
  QString imagesDir() const { return m_imagesDir; }
  const Ontology* ontology() const { return m_ontology.get(); }
  std::shared_ptr<const Ontology> ontologyPtr() const { return m_ontology; }
  QUndoStack* undoStack() { return &m_undo; }

  // Edits (each one undoable). Class and predicate names are added to the vocabularies as needed.
  int addObject(int image, const QString& className, const Box& box);
  void removeObject(int image, int object);
  /** `merge`: successive moves of the same object (a drag, arrow nudges) become one undo step. */
  void setBox(int image, int object, const Box& box, bool merge = false);
  void setObjectClass(int image, int object, const QString& className);
  bool addTriplet(int image, int subject, const QString& predicate, int object);
  void removeTriplet(int image, int triplet);
  void setTripletPredicate(int image, int triplet, const QString& predicate);
  /** Applies what a review finding suggests (change the predicate, reverse, add the triplet, delete the duplicate,
   *  change the class) as one undo step. `reviewed`: the dataset the review saw, for the names. False, with `why`,
   *  when the image has changed since so that the finding no longer fits (or it suggests nothing). */
  bool applyFinding(const Finding& finding, const Dataset& reviewed, QString* why = nullptr);
  /** A difference from a second annotation of image `image` (`theirs`, on `theirDataset`'s vocabularies) settled as
      one undo step: the image as settleDifference makes it, and the difference marked settled (so Mine, which
      changes nothing, is an undo step too), with `alsoSettled`: the differences the decision leaves behind. */
  void settleDifference(int image, const ImageDifference& difference, SettleChoice choice, const SceneGraph& theirs, const Dataset& theirDataset,
                        const std::vector<std::string>& alsoSettled = {});

  // Model assistance (each step undoable): proposals to accept or reject, suggestions to accept or reject.
  const ImageAssist& assist(int image) const;
  /** Replaces the image's proposals (a detector's run). */
  void setProposals(int image, std::vector<Proposal> proposals);
  /** The proposal becomes an object (of `className` if given, else its own class, else its detector label); returns the object. */
  int acceptProposal(int image, int proposal, const QString& className = {});
  void rejectProposal(int image, int proposal);
  /** Every proposal at or above `threshold`, in one step; returns how many. */
  int acceptProposalsAbove(int image, float threshold);
  /** Triplets (dataset predicate ids) added in one step, as "accept top N" does; returns how many were new. */
  int acceptSuggestions(int image, const std::vector<Triplet>& triplets);
  void rejectSuggestion(int image, const Triplet& triplet);

  QString objectName(int image, int object) const;  // "chair 2"
  QString className(int cls) const;
  QString predicateName(int p) const;
  const std::vector<Violation>& violations(int image) const;
  int totalViolations() const;
  int imagesWithViolations() const;
  int annotatedImages() const;  // images with at least one triplet
  /** Implied triplets of an image (inverse, symmetric, transitive, subproperty), not in the image. */
  std::vector<Implication> implied(int image) const;
  /** Every ontology predicate for the pair, allowed ones first. */
  std::vector<PairPredicate> predicateOptions(int image, int subject, int object) const;
  /** Ontology classes for the class picker: label and hierarchy path. */
  std::vector<std::pair<QString, QString>> classOptions() const;

  bool save(QString* error);
  bool saveAs(const QString& path, QString* error);
  bool exportTeresa(const QString& dir, QString* error) const;
  /** Writes the dataset in a writable format by name ("sgg-coco", "psg", "label-studio", "teresa", "ogsgg-json"); the
   *  document keeps its own file. */
  bool exportDataset(const QString& path, const std::string& format, QString* error) const;
  bool isModified() const { return !m_undo.isClean(); }
  /** The side file autosaves go to, and whether one newer than the dataset is waiting. */
  static QString autosavePath(const QString& datasetPath);
  static bool hasNewerAutosave(const QString& datasetPath);
  /** Writes the side file now; on failure keeps the error (autosaveError()), emits autosaveChanged() and
   *  tries again after kAutosaveRetryMs, until a write succeeds or the document is saved. */
  bool writeAutosave();
  void discardAutosave();
  void setAutosaveDelay(int ms) { m_autosaveDelay = ms; m_autosaveTimer.setInterval(ms); }
  /** Why the last autosave failed; empty when it did not. */
  QString autosaveError() const { return m_autosaveError; }
  static constexpr int kAutosaveRetryMs = 10000;

 signals:
  void reset();               // a new dataset or ontology: everything changes
  void imageEdited(int image);
  void violationsChanged();
  void semanticsChanged();    // the predict view redraws its OG-SGG graph, the ontology view its tensor
  void autosaveChanged();  // an autosave failed, or succeeded after failing

 private:
  friend class ImageEditCommand;
  /** The undo commands' one way in: an image, the vocabularies and the image's review state, replaced wholesale. */
  void apply(int image, const ImageEditCommand::State& state);
  void rebind();
  void revalidate(int image);
  void revalidateAll();
  /** An edit in the making: the image and vocabularies it will leave (a new name is added to these copies). */
  struct Draft {
    SceneGraph image;
    Vocabulary classes, predicates;
    ImageAssist assist;
    int classId(const QString& name) { return classes.add(name.toStdString()); }
    int predicateId(const QString& name) { return predicates.add(name.toStdString()); }
  };
  Draft draft(int image) const { return {this->image(image), m_dataset.classes, m_dataset.predicates, assist(image)}; }
  void pushEdit(int image, Draft after, const QString& text, qint64 mergeId = -1);

  Dataset m_dataset;
  std::shared_ptr<const Ontology> m_ontology;
  std::unique_ptr<Reasoner> m_reasoner;
  Semantics m_semantics = Semantics::Restrictions;
  std::vector<std::vector<Violation>> m_violations;
  std::vector<ImageAssist> m_assist;  // per image
  std::vector<int> m_revisions;       // per image, see revision()
  int m_generation = 0;
  QString m_path, m_namesPath, m_imagesDir;
  QString m_annotator;
  // The format the dataset came in, when Save may write it in place ("ogsgg-json", "sgg-coco"); "" when it came
  // from a format Save does not write over (VG-SGG .h5, a TERESA folder): Save As then writes og-sgg JSON.
  std::string m_format = "ogsgg-json";
  QUndoStack m_undo;
  QTimer m_autosaveTimer;
  int m_autosaveDelay = 2000;
  QString m_autosaveError;
};

}  // namespace ogsgg
