#pragma once
// The project file (`.geste`, JSON): everything needed to reopen the same view of a session —
// the source file (path, size and SHA-256 of its bytes), how it was read (rate, column
// mapping, format), the calibration in use (embedded, and where it came from), the processing
// options, the event markers, the visible range, the cursors and the selected range.
//
//   {"format": "geste-project", "version": 1, "software": "geste 0.1.0",
//    "source": {"path": "/abs/session.txt", "relative_path": "session.txt",
//               "size_bytes": 1234, "sha256": "…",
//               "read": {"rate_hz": null, "columns": null, "format": ""}},
//    "calibration": null | {"origin": {"kind": "file", "path": "…", "session_path": ""},
//                           "data": {…the geste-calibration JSON…}},
//    "processing": {"profile": "medallion", "mode": "static", "method": "triad", …},
//    "markers": [{"id": 1, "name": "Release", "time_s": 7.42}],
//    "view": {"begin_s": 0, "end_s": 14.8}, "cursors": {"a_s": null, "b_s": null,
//    "range": null}}
//
// The calibration is embedded rather than referenced: the project reopens with the numbers it
// was saved with even if the calibration file is later replaced. Only the options the side
// panel edits are stored (mode, method, free axis, static interval, ZUPT, kinematics, site,
// g, inclination, north, filters, mass, bands); thresholds keep their defaults. A source is
// found by its absolute path, else next to the project (both moved together); checkSource
// tells which, and whether its bytes are still the ones saved — a changed or missing source
// is reported, never used silently (ProjectController).

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "ui/models/markers.h"
#include "ui/models/processing_state.h"
#include "ui/plot/time_range.h"
#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/io/session_reader.h"
#include "core/pipeline/processing_options.h"

namespace geste::app {

struct ProjectDocument {
  // Source: the absolute path when saved, and its fingerprint.
  std::string source_path;
  std::uint64_t source_size_bytes = 0;
  std::string source_sha256;  // lower-case hex
  // Relative to the project's folder, as read from the file (projectToJson computes its own).
  std::string source_relative_path;
  // How it was read (io::ReadOptions without progress): --rate, --columns, --format.
  std::optional<double> rate_hz;
  std::optional<std::vector<std::string>> column_roles;
  std::string read_format;

  std::optional<Calibration> calibration;
  CalibrationSource calibration_source;
  pipeline::ProcessingOptions options;  // calibration and progress unused (above / none)
  bool bands_wanted = false;

  std::vector<Marker> markers;
  std::optional<TimeRange> view;
  std::optional<double> cursor_a_s;
  std::optional<double> cursor_b_s;
  std::optional<TimeRange> range;

  io::ReadOptions readOptions() const;
  void setReadOptions(const io::ReadOptions& options);
};

// The JSON text (2-space indent, newline at the end). `project_path` is where it will be
// written: the source's relative_path is taken from its folder.
std::string projectToJson(const ProjectDocument& document, const std::string& project_path);
// Strict about what it uses, with the key in the message ("p.geste: processing.mode: expected
// \"static\" or \"dynamic\", found \"sideways\""); unknown keys are ignored.
Result<ProjectDocument> parseProjectJson(std::string_view text, std::string_view source_name);

// Atomic, as every file Geste writes.
Status writeProjectFile(const std::string& path, const ProjectDocument& document);
// Reads and parses (errors name `path`).
Result<ProjectDocument> readProjectFile(const std::string& path);

// Where the source is now, and whether it is the file that was saved.
struct SourceCheck {
  enum class State {
    kSame,     // at its saved path, same bytes
    kMoved,    // not at its saved path, but next to the project with the same bytes
    kChanged,  // found (path below) but its bytes differ from the saved ones
    kMissing,  // neither at its path nor next to the project
  };
  State state = State::kMissing;
  std::string path;    // the file found ("" when missing)
  std::string sha256;  // of the file found
};
// `project_path`: the .geste file (for the "next to the project" look-up). Errors: kCancelled.
Result<SourceCheck> checkSource(const ProjectDocument& document, const std::string& project_path,
                                const ProgressCallback& progress = {});

// Path and fingerprint of a source file into the document (the size and SHA-256 of its
// bytes). Errors: kIo naming the file.
Status fingerprintSource(ProjectDocument& document, const std::string& source_path,
                         const ProgressCallback& progress = {});

}  // namespace geste::app
