#include "widgets/shell/project_file.h"

#include <algorithm>
#include <tuple>

#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QObject>

#include "core/util/atomic_file.h"
#include "core/util/text.h"

namespace ogsgg {
namespace {

QString shown(const QString& path) { return QString::fromStdString(printable(path.toStdString())); }

bool hasControl(const QString& s) {
  return std::any_of(s.begin(), s.end(), [](QChar c) { return c.unicode() < 0x20 || c.unicode() == 0x7f; });
}

}  // namespace

std::optional<Project> Project::read(const QString& path, QString* error) {
  auto fail = [&](const QString& why) {
    if (error) *error = QObject::tr("%1: %2").arg(shown(path), why);
    return std::nullopt;
  };
  const std::string file = path.toStdString();
  if (const std::string problem = fileProblem(file); !problem.empty()) return fail(QString::fromStdString(problem));
  if (QFileInfo(path).size() > kMaxBytes)
    return fail(QObject::tr("is %1 bytes; a project file is at most %2 (is this a project file?)").arg(QFileInfo(path).size()).arg(kMaxBytes));
  std::string bytes;
  if (!readFile(file, bytes)) return fail(QString::fromStdString(readProblem(file)));
  if (static_cast<qint64>(bytes.size()) > kMaxBytes) return fail(QObject::tr("grew past %1 bytes while being read").arg(kMaxBytes));
  QJsonParseError parse;
  const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(bytes), &parse);
  if (parse.error != QJsonParseError::NoError)
    return fail(QObject::tr("not a project file: line %1: %2")
                    .arg(lineOfOffset(bytes, static_cast<size_t>(std::max(0, parse.offset))))
                    .arg(parse.errorString()));
  if (!doc.isObject()) return fail(QObject::tr("not a project file: the top level is not a JSON object"));
  const QDir base = QFileInfo(path).absoluteDir();
  const QJsonObject o = doc.object();
  Project p;
  for (auto [key, out, required] : {std::tuple{"ontology", &p.ontology, false}, std::tuple{"dataset", &p.dataset, true},
                                    std::tuple{"images", &p.images, false}}) {
    const QJsonValue v = o.value(QLatin1String(key));
    if (v.isUndefined() || v.isNull()) {
      if (required) return fail(QObject::tr("not a project file: no \"%1\" field").arg(QLatin1String(key)));
      continue;
    }
    if (!v.isString()) return fail(QObject::tr("field \"%1\": expected a path (a string)").arg(QLatin1String(key)));
    const QString s = v.toString();
    if (hasControl(s)) return fail(QObject::tr("field \"%1\": the path holds a control character").arg(QLatin1String(key)));
    if (s.isEmpty()) {
      if (required) return fail(QObject::tr("field \"%1\": the path is empty").arg(QLatin1String(key)));
      continue;
    }
    *out = QDir::cleanPath(base.absoluteFilePath(s));
  }
  if (const QJsonValue v = o.value(QLatin1String("annotator")); !v.isUndefined() && !v.isNull()) {
    if (!v.isString()) return fail(QObject::tr("field \"annotator\": expected a name (a string)"));
    if (hasControl(v.toString())) return fail(QObject::tr("field \"annotator\": the name holds a control character"));
    if (v.toString().size() > 200) return fail(QObject::tr("field \"annotator\": the name is longer than 200 characters"));
    p.annotator = v.toString();
  }
  return p;
}

bool Project::write(const QString& path, QString* error) const {
  const QDir base = QFileInfo(path).absoluteDir();
  auto relative = [&](const QString& p) { return p.isEmpty() ? p : base.relativeFilePath(p); };
  QJsonObject o{{QStringLiteral("ontology"), relative(ontology)},
                {QStringLiteral("dataset"), relative(dataset)},
                {QStringLiteral("images"), relative(images)}};
  if (!annotator.isEmpty()) o.insert(QStringLiteral("annotator"), annotator);
  // Through core's atomic writer, as every save: a symlink's target is written, a device is never replaced.
  const QByteArray bytes = QJsonDocument(o).toJson();
  if (auto st = writeFileAtomic(path.toStdString(), std::string_view(bytes.constData(), static_cast<size_t>(bytes.size()))); !st) {
    if (error) *error = QString::fromStdString(st.error().what());
    return false;
  }
  return true;
}

}  // namespace ogsgg
