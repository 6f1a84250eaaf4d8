// ogsgg-studio: the desktop app. Usage: ogsgg-studio [ONTOLOGY]

#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>

#include "widgets/ontology/ontology_panel.h"
#include "widgets/shell/main_window.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("OG-SGG Studio"));
  QApplication::setOrganizationName(QStringLiteral("ogsgg"));
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("Ontology-guided scene graph generation studio"));
  parser.addHelpOption();
  parser.addPositionalArgument(QStringLiteral("ontology"), QStringLiteral("OWL ontology to open"));
  QCommandLineOption shot(QStringLiteral("screenshot"), QStringLiteral("Save a PNG of the window to FILE and quit."),
                          QStringLiteral("FILE"));
  parser.addOption(shot);
  parser.process(app);

  ogsgg::MainWindow window;
  const QStringList args = parser.positionalArguments();
  QString path = args.isEmpty() ? QString() : args.front();
  if (path.isEmpty()) {
    // First run: open the project's own ontology beside the executable or in the source tree.
    for (const QString& candidate : {QStringLiteral(OGSGG_DATA_DIR "/ontologies/teresa.owl")})
      if (QFileInfo::exists(candidate)) path = candidate;
  }
  if (!path.isEmpty()) window.openOntology(path);
  window.show();
  if (parser.isSet(shot)) {
    window.ontologyPanel()->grab();  // lay out once before the real grab
    QApplication::processEvents();
    window.grab().save(parser.value(shot));
    return 0;
  }
  return app.exec();
}
