// The studio's project file: paths stored relative to it (a project folder moves whole), and every
// hostile file refused with a sentence naming the file and what is wrong, never read forever.

#include <sys/stat.h>

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "widgets/shell/project_file.h"

using namespace ogsgg;

namespace {

QString writeBytes(const QTemporaryDir& tmp, const QString& name, const QByteArray& bytes) {
  const QString path = tmp.filePath(name);
  QFile f(path);
  if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size()) qFatal("cannot write %s", qPrintable(path));
  return path;
}

}  // namespace

class ProjectFileTest : public QObject {
  Q_OBJECT
 private slots:
  void roundTripIsRelativeAndMoves() {
    QTemporaryDir tmp;
    QDir().mkpath(tmp.filePath(QStringLiteral("a/data/images")));
    const Project p{tmp.filePath(QStringLiteral("a/teresa.owl")), tmp.filePath(QStringLiteral("a/data/d.json")),
                    tmp.filePath(QStringLiteral("a/data/images"))};
    QString error;
    QVERIFY2(p.write(tmp.filePath(QStringLiteral("a/p.ogsgg-project")), &error), qPrintable(error));
    QFile f(tmp.filePath(QStringLiteral("a/p.ogsgg-project")));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    QVERIFY2(text.contains("\"data/d.json\"") && !text.contains(tmp.path().toUtf8()), text.constData());
    f.close();
    const auto again = Project::read(tmp.filePath(QStringLiteral("a/p.ogsgg-project")), &error);
    QVERIFY2(again, qPrintable(error));
    QCOMPARE(*again, p);
    // The whole folder moved: the project follows.
    QVERIFY(QDir().rename(tmp.filePath(QStringLiteral("a")), tmp.filePath(QStringLiteral("b"))));
    const auto moved = Project::read(tmp.filePath(QStringLiteral("b/p.ogsgg-project")), &error);
    QVERIFY2(moved, qPrintable(error));
    QCOMPARE(moved->dataset, tmp.filePath(QStringLiteral("b/data/d.json")));
  }

  void optionalFieldsStayEmpty() {
    QTemporaryDir tmp;
    const Project p{{}, tmp.filePath(QStringLiteral("d.json")), {}};
    QString error;
    QVERIFY(p.write(tmp.filePath(QStringLiteral("p.ogsgg-project")), &error));
    const auto again = Project::read(tmp.filePath(QStringLiteral("p.ogsgg-project")), &error);
    QVERIFY2(again, qPrintable(error));
    QCOMPARE(*again, p);
    QVERIFY(again->images.isEmpty() && again->ontology.isEmpty());
  }

  void hostileFilesAreRefused_data() {
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("expected");
    QTest::newRow("empty") << QByteArray() << QStringLiteral("not a project file: line 1");
    QTest::newRow("truncated") << QByteArray("{\"dataset\": \"d.js") << QStringLiteral("not a project file: line 1");
    QTest::newRow("line named") << QByteArray("{\n\"dataset\": \"d.json\",\n]") << QStringLiteral("line 3");
    QTest::newRow("trailing data") << QByteArray("{\"dataset\": \"d.json\"} {}") << QStringLiteral("not a project file");
    QTest::newRow("an array") << QByteArray("[\"d.json\"]") << QStringLiteral("the top level is not a JSON object");
    QTest::newRow("no dataset") << QByteArray("{\"ontology\": \"t.owl\"}") << QStringLiteral("no \"dataset\" field");
    QTest::newRow("dataset a number") << QByteArray("{\"dataset\": 7}") << QStringLiteral("field \"dataset\": expected a path");
    QTest::newRow("number out of range") << QByteArray("{\"dataset\": 1e400}") << QStringLiteral("not a project file: line 1");
    QTest::newRow("ontology an array") << QByteArray("{\"dataset\": \"d.json\", \"ontology\": [\"t.owl\"]}")
                                       << QStringLiteral("field \"ontology\": expected a path");
    QTest::newRow("empty dataset") << QByteArray("{\"dataset\": \"\"}") << QStringLiteral("field \"dataset\": the path is empty");
    QTest::newRow("control character") << QByteArray("{\"dataset\": \"d\\u0000.json\"}")
                                       << QStringLiteral("field \"dataset\": the path holds a control character");
    QTest::newRow("binary") << QByteArray("\x89PNG\r\n\x1a\n\0\0", 10) << QStringLiteral("not a project file");
  }
  void hostileFilesAreRefused() {
    QFETCH(QByteArray, bytes);
    QFETCH(QString, expected);
    QTemporaryDir tmp;
    const QString path = writeBytes(tmp, QStringLiteral("p.ogsgg-project"), bytes);
    QString error;
    QVERIFY(!Project::read(path, &error));
    QVERIFY2(error.startsWith(path + QStringLiteral(": ")), qPrintable(error));
    QVERIFY2(error.contains(expected), qPrintable(error));
  }

  void notRegularFilesAreNotRead() {
    QTemporaryDir tmp;
    QString error;
    QVERIFY(!Project::read(tmp.filePath(QStringLiteral("missing.ogsgg-project")), &error));
    QVERIFY2(error.contains(QStringLiteral("no such file")), qPrintable(error));
    QVERIFY(!Project::read(tmp.path(), &error));
    QVERIFY2(error.contains(QStringLiteral("is a folder")), qPrintable(error));
    QVERIFY(!Project::read(QStringLiteral("/dev/zero"), &error));
    QVERIFY2(error.contains(QStringLiteral("not a regular file")), qPrintable(error));
    const QString fifo = tmp.filePath(QStringLiteral("fifo.ogsgg-project"));
    QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
    QVERIFY(!Project::read(fifo, &error));  // would block forever if opened
    QVERIFY2(error.contains(QStringLiteral("not a regular file")), qPrintable(error));
  }

  void hugeFilesAreNotRead() {
    QTemporaryDir tmp;
    const QString path = tmp.filePath(QStringLiteral("huge.ogsgg-project"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly) && f.resize(qint64(1) << 30));  // 1 GiB, sparse
    f.close();
    QString error;
    QVERIFY(!Project::read(path, &error));
    QVERIFY2(error.contains(QStringLiteral("a project file is at most")), qPrintable(error));
  }

  void controlCharactersInTheFileNameAreEscaped() {
    QTemporaryDir tmp;
    const QString path = tmp.filePath(QStringLiteral("a\nb.ogsgg-project"));
    QString error;
    QVERIFY(!Project::read(path, &error));
    QVERIFY2(!error.contains(QLatin1Char('\n')) && error.contains(QStringLiteral("a\\nb")), qPrintable(error));
  }
};

QTEST_GUILESS_MAIN(ProjectFileTest)
#include "project_file_test.moc"
