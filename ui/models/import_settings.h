#pragma once
// What the import dialog remembers (QSettings), per file pattern: the column roles a user
// chose and the rate they gave, so the next file of the same series ("pose-4.txt" after
// "pose-3.txt") opens with the same mapping. The pattern is the file name with every run of
// digits made a wildcard ("pose-*.txt"); the folder is left out, since a series is often
// copied elsewhere. A remembered mapping applies only to a file with as many columns.

#include <QString>
#include <optional>
#include <string>
#include <vector>

namespace geste::app {

struct ImportChoice {
  std::vector<std::string> roles;  // one --columns role per file column
  std::optional<double> rate_hz;   // given by the user (files without a time column)
  friend bool operator==(const ImportChoice&, const ImportChoice&) = default;
};

class ImportSettings {
 public:
  // "pose-*.txt" for ".../pose-3.txt"; "*" alone for a name of digits only.
  static QString patternFor(const QString& path);

  // The choice remembered for files like `path` with `column_count` columns, if any.
  std::optional<ImportChoice> recall(const QString& path, std::size_t column_count) const;
  void remember(const QString& path, const ImportChoice& choice);
  void forget(const QString& path);
};

}  // namespace geste::app
