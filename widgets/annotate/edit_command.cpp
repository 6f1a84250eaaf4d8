#include "widgets/annotate/edit_command.h"

#include "widgets/annotate/annotation_document.h"

namespace ogsgg {

ImageEditCommand::ImageEditCommand(AnnotationDocument* document, int image, State before, State after, const QString& text, qint64 mergeKey)
    : m_document(document), m_image(image), m_before(std::move(before)), m_after(std::move(after)), m_mergeKey(mergeKey) {
  setText(text);
}

void ImageEditCommand::undo() { m_document->apply(m_image, m_before); }
void ImageEditCommand::redo() { m_document->apply(m_image, m_after); }

bool ImageEditCommand::mergeWith(const QUndoCommand* other) {
  const auto* o = dynamic_cast<const ImageEditCommand*>(other);
  if (!o || o->m_mergeKey != m_mergeKey || m_mergeKey < 0) return false;
  m_after = o->m_after;
  return true;
}

}  // namespace ogsgg
