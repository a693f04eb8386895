#pragma once
// The pipeline's three modes, behind process() (process.cpp does what they share: options,
// references, rate, calibration, prefilter). Internal to the module.

#include "core/analysis/calibrated_series.h"
#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/model/session.h"
#include "core/pipeline/calibrated_blocks.h"
#include "core/pipeline/processing_options.h"
#include "core/pipeline/processing_result.h"

namespace geste::pipeline::detail {

// Both fill `result` (whose time, rate, references and calibrated curves are already set).
// The static mode reads the calibrated readings from `series` when it is given (prefiltered,
// or kept for the still periods), else block by block from `blocks`.
Status runStatic(const Session& session, const CalibratedBlocks& blocks,
                 const analysis::CalibratedSeries* series, const ProcessingOptions& options,
                 ProcessingResult& result, const ProgressCallback& progress);
Status runDynamic(const Session& session, const analysis::CalibratedSeries& series,
                  const ProcessingOptions& options, ProcessingResult& result,
                  const ProgressCallback& progress);
// `series` is null for a session without field channels (6D, generic readings).
Status runFusion(const Session& session, const analysis::CalibratedSeries* series,
                 const ProcessingOptions& options, ProcessingResult& result,
                 const ProgressCallback& progress);

// Sizes a curve of the result, asking for transparent huge pages first: a 20-minute 1 kHz
// curve is 9.6 MB, 2 300 page faults at 4 KiB, 5 at 2 MiB (the io reader does the same for
// its columns, row_streamer.cpp).
void allocateCurve(std::vector<double>& curve, std::size_t n);

// An Error about the session's file (its path in Error::file).
Error sessionError(const Session& session, ErrorKind kind, std::string message);

// "%.*g" of a number, for messages.
std::string number(double value, int digits = 4);

}  // namespace geste::pipeline::detail
