#pragma once
// LabVIEW Measurement (.lvm) files, per National Instruments' "LabVIEW Measurement File
// Format": file header, one or more segments (each with its own header), X_Columns
// No/One/Multi, Decimal_Separator, empty channels, the Comment column.

#include <string>

#include "core/io/session_reader.h"

namespace geste::io {

// True when the first bytes are an LVM file's signature ("LabVIEW Measurement").
bool looksLikeLvm(std::string_view first_bytes);

Result<Session> readLvm(const std::string& path, const ReadOptions& options);

}  // namespace geste::io
