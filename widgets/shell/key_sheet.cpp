#include "widgets/shell/key_sheet.h"

#include <QKeyEvent>
#include <QPushButton>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace ogsgg {

KeySheet::KeySheet(QWidget* parent) : QDialog(parent) {
  setObjectName(QStringLiteral("shortcutSheet"));
  setWindowTitle(tr("OG-SGG Studio: keys"));
  auto* sheet = new QTextBrowser;
  auto* close = new QPushButton(tr("Close (Esc)"));
  connect(close, &QPushButton::clicked, this, &QDialog::reject);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(sheet, 1);
  layout->addWidget(close, 0, Qt::AlignRight);
  sheet->setHtml(tr("<h3>Annotating</h3><table cellpadding=3>"
                    "<tr><td><b>W</b></td><td>box mode: drag a box, type to filter the classes, Enter</td></tr>"
                    "<tr><td><b>R</b></td><td>relation mode: click subject, click object, pick a predicate (allowed ones first)</td></tr>"
                    "<tr><td><b>Esc</b></td><td>select mode: drag to move, drag a corner to resize (in a picker: cancel it)</td></tr>"
                    "<tr><td><b>Click again</b></td><td>the next box under the cursor (smallest first); View → Objects lists them all</td></tr>"
                    "<tr><td><b>Arrows</b> (Shift: ×10)</td><td>nudge the selected box by one pixel</td></tr>"
                    "<tr><td><b>Delete</b></td><td>delete the selected box (with its triplets) or triplet</td></tr>"
                    "<tr><td><b>I</b></td><td>show the implied triplets (dashed)</td></tr>"
                    "<tr><td><b>F</b>, wheel, middle drag</td><td>fit, zoom about the cursor (the point under it stays), pan</td></tr>"
                    "<tr><td><b>Page Down / Page Up</b></td><td>next / previous image</td></tr>"
                    "<tr><td><b>F5</b></td><td>run the model: baseline and OG-SGG graphs, pruned triplets, metrics</td></tr></table>"
                    "<h3>Model assistance</h3><table cellpadding=3>"
                    "<tr><td><b>D / Shift+D</b></td><td>detect objects in this image / every image (File → Open Detector first)</td></tr>"
                    "<tr><td><b>S</b></td><td>suggest triplets the ontology allows (refreshed after each edit)</td></tr>"
                    "<tr><td><b>Enter, A</b></td><td>accept the proposal or suggestion under review</td></tr>"
                    "<tr><td><b>C</b></td><td>accept the proposal as another class, or change the selected box's class</td></tr>"
                    "<tr><td><b>V</b></td><td>accept the suggestion stated the other way round</td></tr>"
                    "<tr><td><b>X</b></td><td>reject it</td></tr>"
                    "<tr><td><b>Tab</b></td><td>the next proposal or suggestion</td></tr>"
                    "<tr><td><b>Shift+A / Shift+S</b></td><td>accept the proposals of 0.5 or more / the top 5 suggestions</td></tr></table>"
                    "<h3>Review</h3><table cellpadding=3>"
                    "<tr><td><b>Ctrl+Shift+R</b></td><td>review the dataset: likely annotation errors, best first (Review panel)</td></tr>"
                    "<tr><td><b>A, Enter</b> (in the Review panel)</td><td>apply the fix the finding suggests (one undo step)</td></tr>"
                    "<tr><td><b>X, Delete</b> (in the Review panel)</td><td>dismiss the finding (it stays dismissed, kept beside the dataset)</td></tr></table>"
                    "<h3>Compare</h3><table cellpadding=3>"
                    "<tr><td><b>Ctrl+Shift+M</b></td><td>compare with a second annotation of these images (Compare panel)</td></tr>"
                    "<tr><td><b>M / T / B / N</b> (in the Compare panel)</td><td>settle the difference: mine, theirs, both, neither (one undo step)</td></tr></table>"
                    "<h3>Files</h3><table cellpadding=3>"
                    "<tr><td><b>Ctrl+S</b></td><td>save the dataset (atomic; an autosave is kept between saves)</td></tr>"
                    "<tr><td><b>Ctrl+Z / Ctrl+Shift+Z</b></td><td>undo / redo (View → Undo history)</td></tr>"
                    "<tr><td><b>Ctrl+O</b></td><td>open a project</td></tr></table>"));
  resize(620, 820);
}

bool KeySheet::event(QEvent* event) {
  // The focus widget's ShortcutOverride comes up to us: Esc is ours, so the main window's shortcut never sees it.
  if (event->type() == QEvent::ShortcutOverride && static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) {
    event->accept();
    return true;
  }
  return QDialog::event(event);
}

}  // namespace ogsgg
