#include "ui/export/mat_export.h"

#include <matio.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>
#include <vector>

namespace geste::app {
namespace {

struct MatCloser {
  void operator()(mat_t* m) const { Mat_Close(m); }
};
struct VarFreer {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using MatFile = std::unique_ptr<mat_t, MatCloser>;
using MatVar = std::unique_ptr<matvar_t, VarFreer>;

// A column vector viewing `values` (matio does not copy with MAT_F_DONT_COPY_DATA and does
// not free the data either).
MatVar doubleColumn(const char* name, std::span<const double> values) {
  size_t dims[2] = {values.size(), 1};
  return MatVar(Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                              const_cast<double*>(values.data()), MAT_F_DONT_COPY_DATA));
}

// A char row of `text` (kept alive by the caller until written).
matvar_t* charRow(const std::string& text) {
  size_t dims[2] = {1, text.size()};
  return Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UTF8, 2, dims,
                       const_cast<char*>(text.data()), MAT_F_DONT_COPY_DATA);
}

// A rows×cols cell of strings, column-major as MATLAB stores it.
MatVar stringCell(const char* name, const std::vector<std::string>& texts, size_t rows,
                  size_t cols) {
  size_t dims[2] = {rows, cols};
  MatVar cell(Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0));
  if (!cell) return cell;
  for (size_t i = 0; i < texts.size(); ++i) Mat_VarSetCell(cell.get(), static_cast<int>(i), charRow(texts[i]));
  return cell;
}

}  // namespace

std::string matVariableName(const std::string& column) {
  std::string out;
  for (const char c : column) {
    const bool word = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (word) {
      out += c;
    } else if (!out.empty() && out.back() != '_') {
      out += '_';
    } else if (c == '_' && out.empty()) {
      out += '_';
    }
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  if (out.empty() || !((out[0] >= 'a' && out[0] <= 'z') || (out[0] >= 'A' && out[0] <= 'Z'))) {
    out = "x" + out;
  }
  if (out.size() > 63) out.resize(63);
  return out;
}

std::string matioVersion() {
  int major = 0, minor = 0, release = 0;
  Mat_GetLibraryVersion(&major, &minor, &release);
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(release);
}

Status writeCurvesMat(const ExportCurves& curves, const CsvExportRequest& request,
                      const ProgressCallback& progress) {
  if (std::string why; !request.isValid(&why)) return atPath(Error::usage(why), request.path);
  std::vector<const ExportCurve*> chosen;
  for (const ExportCurve& c : curves.curves()) {
    if (std::find(request.columns.begin(), request.columns.end(), c.column) !=
        request.columns.end()) {
      chosen.push_back(&c);
    }
  }
  if (chosen.size() != request.columns.size()) {
    return atPath(Error::usage("a chosen curve is not in the result any more: export again"),
                  request.path);
  }
  const TimeBase& time = curves.time();
  std::size_t first = 0, last = time.size();
  if (request.range) std::tie(first, last) = rowsIn(time, *request.range);
  if (first >= last) {
    return atPath(Error::usage("the selected range holds no sample: select a wider range"),
                  request.path);
  }
  std::vector<double> times(last - first);
  for (std::size_t i = first; i < last; ++i) times[i - first] = time.at(i);

  std::vector<std::string> names, variables, units;
  std::set<std::string> taken = {"time_s", "geste_columns", "geste_variables", "geste_units",
                                 "geste_metadata"};
  for (const ExportCurve* c : chosen) {
    std::string v = matVariableName(c->column);
    for (int k = 2; taken.count(v) != 0; ++k) v = matVariableName(c->column) + "_" + std::to_string(k);
    taken.insert(v);
    names.push_back(c->column);
    variables.push_back(v);
    units.push_back(c->unit);
  }

  const std::string temporary = request.path + ".part";
  std::error_code ec;
  std::filesystem::remove(temporary, ec);
  const std::string header = "MATLAB 5.0 MAT-file, written by Geste";
  Status status;
  {
    MatFile mat(Mat_CreateVer(temporary.c_str(), header.c_str(), MAT_FT_MAT5));
    if (!mat) {
      return Error::io(request.path, "cannot create the file (is the folder writable?)");
    }
    const auto write = [&](MatVar var) -> Status {
      if (!var || Mat_VarWrite(mat.get(), var.get(), MAT_COMPRESSION_ZLIB) != 0) {
        return Error::io(request.path, "writing failed (is the disk full?)");
      }
      return {};
    };
    const double steps = static_cast<double>(chosen.size() + 2);
    status = write(doubleColumn("time_s", times));
    for (std::size_t i = 0; status && i < chosen.size(); ++i) {
      if (!reportProgress(progress, static_cast<double>(i + 1) / steps)) {
        status = Error::cancelled();
        break;
      }
      status = write(doubleColumn(variables[i].c_str(),
                                  chosen[i]->values.subspan(first, last - first)));
    }
    if (status) status = write(stringCell("geste_columns", names, 1, names.size()));
    if (status) status = write(stringCell("geste_variables", variables, 1, variables.size()));
    if (status) status = write(stringCell("geste_units", units, 1, units.size()));
    if (status && !request.metadata.empty()) {
      std::vector<std::string> cells(2 * request.metadata.size());
      for (std::size_t i = 0; i < request.metadata.size(); ++i) {
        cells[i] = request.metadata[i].first;  // column-major: keys, then values
        cells[request.metadata.size() + i] = request.metadata[i].second;
      }
      status = write(stringCell("geste_metadata", cells, request.metadata.size(), 2));
    }
  }
  if (status && !reportProgress(progress, 1.0)) status = Error::cancelled();
  if (!status) {
    std::filesystem::remove(temporary, ec);
    return status;
  }
  std::filesystem::rename(temporary, request.path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    return Error::io(request.path, "cannot replace the file: " + ec.message());
  }
  return {};
}

}  // namespace geste::app
