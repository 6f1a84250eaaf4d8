// ogsgg-studio: the desktop app.
// Usage: ogsgg-studio [ONTOLOGY] [--dataset D [--images DIR]] [--project P] [--image N] [--screenshot FILE] [--no-graphs]
// With nothing given it opens the sample robot data: ontologies/teresa.owl and sample_data/teresa-like.

#include <cstdio>

#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QEventLoop>
#include <QFileInfo>
#include <QIcon>
#include <QTimer>

#include "widgets/annotate/annotate_workspace.h"
#include "widgets/assist/assist_controller.h"
#include "widgets/predict/predict_panel.h"
#include "widgets/predict/prediction_runner.h"
#include "widgets/shell/main_window.h"
#include "core/util/module_path.h"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName(QStringLiteral("OG-SGG Studio"));
  QApplication::setOrganizationName(QStringLiteral("ogsgg"));
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("Ontology-guided scene graph generation studio"));
  parser.addHelpOption();
  parser.addPositionalArgument(QStringLiteral("ontology"), QStringLiteral("OWL ontology to open"));
  const QCommandLineOption dataset(QStringLiteral("dataset"), QStringLiteral("Dataset to annotate (og-sgg JSON or TERESA)."), QStringLiteral("FILE"));
  const QCommandLineOption images(QStringLiteral("images"), QStringLiteral("Folder of the dataset's images (default: images/ beside it)."), QStringLiteral("DIR"));
  const QCommandLineOption project(QStringLiteral("project"), QStringLiteral("Project file to open."), QStringLiteral("FILE"));
  const QCommandLineOption image(QStringLiteral("image"), QStringLiteral("Show this image (1-based position in the list)."), QStringLiteral("N"));
  const QCommandLineOption shot(QStringLiteral("screenshot"), QStringLiteral("Save a PNG of the window to FILE and quit."), QStringLiteral("FILE"));
  const QCommandLineOption tab(QStringLiteral("tab"), QStringLiteral("Start on this tab: annotate or ontology."), QStringLiteral("NAME"));
  const QCommandLineOption predict(QStringLiteral("predict"), QStringLiteral("Run the embedded model on the shown image (as F5)."));
  parser.addOption(predict);
  const QCommandLineOption size(QStringLiteral("size"), QStringLiteral("Window size, e.g. 1700x1100."), QStringLiteral("WxH"));
  parser.addOption(size);
  const QCommandLineOption proposals(QStringLiteral("proposals"), QStringLiteral("Import proposals to review (ogsgg detect's dataset)."), QStringLiteral("FILE"));
  parser.addOption(proposals);
  const QCommandLineOption suggest(QStringLiteral("suggest"), QStringLiteral("Suggest triplets for the shown image (as S)."));
  parser.addOption(suggest);
  const QCommandLineOption noGraphs(QStringLiteral("no-graphs"), QStringLiteral("Start with the scene graph dock closed."));
  parser.addOption(noGraphs);
  const QCommandLineOption violation(QStringLiteral("violation"), QStringLiteral("Select this violation of the image (1-based)."), QStringLiteral("N"));
  for (const auto& o : {dataset, images, project, image, shot, tab, violation}) parser.addOption(o);
  parser.process(app);

  ogsgg::MainWindow window;
  // The source tree in a build, <prefix>/share/ogsgg when installed.
  const QString data = QString::fromStdString(ogsgg::dataDir());
  const QString vectors = data + QStringLiteral("/resources/vectors/wordnet-250.vec");
  QApplication::setWindowIcon(QIcon(data + QStringLiteral("/resources/icons/ogsgg-studio.svg")));
  window.predictPanel()->runner()->setDefaultModel(data + QStringLiteral("/resources/models/embedded.safetensors"), vectors);
  window.assist()->setSuggestionModel(data + QStringLiteral("/resources/models/robot-assist.safetensors"), vectors);
  const QStringList args = parser.positionalArguments();
  // A project file given alone (how a file manager opens it through the .desktop entry) is opened as --project.
  const bool projectArg = args.size() == 1 && args.front().endsWith(QStringLiteral(".ogsgg-project"));
  if (parser.isSet(project) || projectArg) {
    window.openProjectFile(projectArg ? args.front() : parser.value(project));
  } else {
    const QString onto = args.isEmpty() ? data + QStringLiteral("/ontologies/teresa.owl") : args.front();
    QString ds = parser.value(dataset);
    if (ds.isEmpty() && args.isEmpty()) ds = data + QStringLiteral("/sample_data/teresa-like/teresa-like.json");  // first run: the sample data
    if (ds.isEmpty()) window.openOntology(onto);
    else window.openProject({onto, ds, parser.value(images)});
  }
  if (parser.isSet(image)) window.workspace()->setImage(parser.value(image).toInt() - 1);
  if (parser.value(tab) == QStringLiteral("ontology")) window.tabs()->setCurrentIndex(1);
  if (parser.isSet(violation)) window.workspace()->showViolation(parser.value(violation).toInt() - 1);
  if (parser.isSet(size)) {
    const QStringList wh = parser.value(size).split(QLatin1Char('x'));
    if (wh.size() == 2) window.resize(wh[0].toInt(), wh[1].toInt());
  }
  if (parser.isSet(noGraphs))
    if (auto* dock = window.findChild<QDockWidget*>(QStringLiteral("predictDock"))) dock->hide();
  window.show();
  if (parser.isSet(proposals)) {
    QString error;
    if (window.assist()->importProposals(parser.value(proposals), &error) <= 0) std::fprintf(stderr, "ogsgg-studio: %s\n", qPrintable(error));
  }
  if (parser.isSet(suggest)) {
    QEventLoop wait;
    QObject::connect(window.assist(), &ogsgg::AssistController::suggestionsChanged, &wait, [&] {
      if (!window.assist()->isSuggesting()) wait.quit();
    });
    QObject::connect(window.assist(), &ogsgg::AssistController::failed, &wait, &QEventLoop::quit);
    window.assist()->suggest();
    wait.exec();
  }
  if (parser.isSet(predict)) {
    QEventLoop wait;
    QObject::connect(window.predictPanel(), &ogsgg::PredictPanel::predicted, &wait, &QEventLoop::quit);
    QObject::connect(window.predictPanel(), &ogsgg::PredictPanel::failed, &wait, &QEventLoop::quit);
    window.predictPanel()->predict();
    wait.exec();
  }
  if (parser.isSet(shot)) {
    window.grab();  // lay out once before the real grab
    QApplication::processEvents();
    window.grab().save(parser.value(shot));
    return 0;
  }
  return app.exec();
}
