#pragma once
// What every GUI test does first, so it is hermetic: Qt's test-mode paths and settings of its own (no
// user's recent projects), the sample data copied into a temporary folder (an autosave a user left beside
// sample_data/ cannot reach it), and a watchdog that fails the test at once, with the dialog's text, when
// a modal dialog it did not expect opens (instead of waiting for ctest's timeout).

#include <QApplication>
#include <QMouseEvent>
#include <QDir>
#include <QFile>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>

namespace ogsgg::test {

inline QString repoFile(const char* relative) { return QStringLiteral(OGSGG_SOURCE_DIR "/") + QString::fromUtf8(relative); }

inline void hermeticGuiTest(const char* name) {
  QStandardPaths::setTestModeEnabled(true);
  QCoreApplication::setOrganizationName(QStringLiteral("ogsgg-tests"));
  QCoreApplication::setApplicationName(QString::fromUtf8(name));
  QSettings().clear();
  auto* watchdog = new QTimer(qApp);
  QObject::connect(watchdog, &QTimer::timeout, [] {
    QWidget* modal = QApplication::activeModalWidget();
    if (!modal) return;
    const auto* box = qobject_cast<QMessageBox*>(modal);
    qFatal("an unexpected modal dialog opened: \"%s\" %s", qPrintable(modal->windowTitle()), box ? qPrintable(box->text()) : "");
  });
  watchdog->start(200);
}

/** The sample robot dataset (JSON, names, images) copied into `tmp`; returns the copy's dataset path. */
inline QString sampleDatasetCopy(const QTemporaryDir& tmp) {
  const QString from = repoFile("sample_data/teresa-like"), to = tmp.filePath(QStringLiteral("teresa-like"));
  QDir().mkpath(to + QStringLiteral("/images"));
  for (const char* f : {"teresa-like.json", "teresa-like-names.json"})
    QFile::copy(from + QLatin1Char('/') + QLatin1String(f), to + QLatin1Char('/') + QLatin1String(f));
  for (const QString& image : QDir(from + QStringLiteral("/images")).entryList(QDir::Files))
    QFile::copy(from + QStringLiteral("/images/") + image, to + QStringLiteral("/images/") + image);
  return to + QStringLiteral("/teresa-like.json");
}

/** A mouse event on a widget, as the window system delivers it (left button unless a move). */
inline void mouseEvent(QWidget* w, QEvent::Type type, const QPoint& at, Qt::MouseButtons buttons) {
  QMouseEvent e(type, QPointF(at), w->mapToGlobal(QPointF(at)), type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons, Qt::NoModifier);
  QApplication::sendEvent(w, &e);
}

inline void mouseClickAt(QWidget* w, const QPoint& at) {
  mouseEvent(w, QEvent::MouseButtonPress, at, Qt::LeftButton);
  mouseEvent(w, QEvent::MouseButtonRelease, at, Qt::NoButton);
}

/** A press, two moves and a release between two points of a widget. */
inline void mouseDrag(QWidget* w, const QPoint& a, const QPoint& b) {
  mouseEvent(w, QEvent::MouseButtonPress, a, Qt::LeftButton);
  mouseEvent(w, QEvent::MouseMove, (a + b) / 2, Qt::LeftButton);
  mouseEvent(w, QEvent::MouseMove, b, Qt::LeftButton);
  mouseEvent(w, QEvent::MouseButtonRelease, b, Qt::NoButton);
}

}  // namespace ogsgg::test
