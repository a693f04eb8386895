#pragma once
// CSV in another dialect than docs/cli.md's: the workbench's "French Excel" export
// (semicolon-separated, decimal comma, a UTF-8 byte-order mark so Excel takes the file for
// UTF-8 rather than Windows-1252). The standard dialect is not re-implemented here: it goes
// to io::writeCsv itself, so a standard export is the CLI's bytes by construction.
//
// Added beside csv_writer.h rather than as an option of writeCsv, so the contract other
// people's scripts rely on (writeCsv, docs/cli.md "Output CSV") stays exactly as it is.
// Numbers keep std::to_chars' shortest round-trip digits with the point replaced by the
// dialect's decimal separator: the session readers take such a file back bit for bit.

#include <string>
#include <vector>

#include "core/common/result.h"
#include "core/io/csv_writer.h"
#include "core/model/session.h"

namespace geste::io {

struct CsvDialect {
  char delimiter = ',';          // ',' ';' or '\t'
  char decimal_separator = '.';  // '.' or ','
  bool utf8_bom = false;         // EF BB BF before everything (Excel's cue for UTF-8)

  // docs/cli.md's: comma, point, no BOM.
  bool isStandard() const;
  // A known delimiter and separator, and not the same character (the file could not be read).
  bool isValid(std::string* why) const;
  friend bool operator==(const CsvDialect&, const CsvDialect&) = default;
};

// docs/cli.md: `,` and `.`, no BOM.
CsvDialect standardCsvDialect();
// What a French-locale Excel opens with a double click: `;` and `,`, with a BOM.
CsvDialect frenchExcelCsvDialect();

// writeCsv's checks, layout and atomic write in `dialect`: the standard dialect calls
// writeCsv; any other writes the same rows with its delimiter and decimal separator (a header
// cell holding the delimiter is quoted too). Refuses (kUsage, nothing written) an invalid
// dialect.
Status writeCsvInDialect(const std::string& path, const TimeBase& time,
                         const std::vector<CsvColumn>& columns, const CsvDialect& dialect,
                         const CsvWriteOptions& options = {});

// A header cell in `dialect` (csvHeaderCell, plus quoting when it holds the delimiter).
std::string csvHeaderCellInDialect(const std::string& name, const CsvDialect& dialect);

}  // namespace geste::io
