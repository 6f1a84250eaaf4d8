#pragma once
// One undoable edit of one image: the image before and after. Moves of the same object merge.

#include <QUndoCommand>

#include "core/scene/scene_graph.h"

namespace ogsgg {

class AnnotationDocument;

class ImageEditCommand : public QUndoCommand {
 public:
  ImageEditCommand(AnnotationDocument* document, int image, SceneGraph before, SceneGraph after, const QString& text, int mergeKey);
  void undo() override;
  void redo() override;
  int id() const override { return m_mergeKey < 0 ? -1 : 1; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  AnnotationDocument* m_document;
  int m_image;
  SceneGraph m_before, m_after;
  int m_mergeKey;  // image·65536 + object for box moves, else −1
};

}  // namespace ogsgg
