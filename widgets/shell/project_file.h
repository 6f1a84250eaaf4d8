#pragma once
// The studio's project file (.ogsgg-project): a small JSON object naming the ontology, the dataset and
// the image folder, stored relative to the project file so a project folder can be moved whole, and the
// annotator's name.

#include <optional>

#include <QString>

namespace ogsgg {

struct Project {
  QString ontology, dataset, images;  // absolute paths; ontology and images may be empty
  QString annotator;                  // who annotates: written into each image they edit (og-sgg JSON "annotator"); may be empty
  bool operator==(const Project&) const = default;
  /** Reads a project file. Refused, with a sentence naming the file and the field: anything but a
   *  regular file, more than kMaxBytes, invalid JSON or trailing data, a missing "dataset", a field
   *  that is not a string, a path holding a NUL or control character. */
  static std::optional<Project> read(const QString& path, QString* error);
  /** Writes it atomically (QSaveFile), paths relative to the file's folder. */
  bool write(const QString& path, QString* error) const;
  static constexpr qint64 kMaxBytes = 1 << 20;
};

}  // namespace ogsgg
