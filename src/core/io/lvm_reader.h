#pragma once
// LabVIEW Measurement (.lvm) files, per National Instruments' "LabVIEW Measurement File
// Format": file header, one or more segments (each with its own header), X_Columns
// No/One/Multi, Decimal_Separator, empty channels, the Comment column.

#include <string>

#include "core/io/session_reader.h"

namespace geste::io {

// True when the first bytes are an LVM file's signature ("LabVIEW Measurement").
bool looksLikeLvm(std::string_view first_bytes);

// The reader's choice of the LVM reader: a name ending in .lvm (any case), or the LVM
// signature after an optional byte-order mark (a .txt saved by LabVIEW's "Write To Measurement
// File" is LVM inside, whatever its name). readSession and previewSession both ask this.
bool isLvmFile(const std::string& path);

// The extension of the last path component with its dot, lower case (".lvm"); empty if none.
std::string lowerExtension(std::string_view path);

Result<Session> readLvm(const std::string& path, const ReadOptions& options);

}  // namespace geste::io
