#pragma once
// One undoable edit of one image: the image before and after, the vocabularies before and after (an
// edit that names a new class or predicate grows them; undo takes the name away again), and the image's
// review state (accepting a proposal adds a box and takes the proposal away, in one step). Moves of the
// same object merge.

#include <QUndoCommand>

#include "core/scene/scene_graph.h"
#include "core/scene/vocabulary.h"
#include "widgets/annotate/image_assist.h"

namespace ogsgg {

class AnnotationDocument;

class ImageEditCommand : public QUndoCommand {
 public:
  struct State {
    SceneGraph image;
    Vocabulary classes, predicates;
    ImageAssist assist;  // proposals waiting for review, rejected suggestions
  };
  ImageEditCommand(AnnotationDocument* document, int image, State before, State after, const QString& text, qint64 mergeKey);
  void undo() override;
  void redo() override;
  int id() const override { return m_mergeKey < 0 ? -1 : 1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  AnnotationDocument* m_document;
  int m_image;
  State m_before, m_after;
  qint64 m_mergeKey;  // image·2³² + object for box moves (no overflow at any image or object count), else −1
};

}  // namespace ogsgg
