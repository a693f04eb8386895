#pragma once
// The pipeline's two modes, behind process() (process.cpp does what they share: options,
// references, rate, calibration, prefilter). Internal to the module.

#include "core/analysis/calibrated_series.h"
#include "core/common/progress.h"
#include "core/common/result.h"
#include "core/model/session.h"
#include "core/pipeline/processing_options.h"
#include "core/pipeline/processing_result.h"

namespace geste::pipeline::detail {

// Both fill `result` (whose time, rate, references and calibrated curves are already set)
// from the calibrated, prefiltered `series`.
Status runStatic(const Session& session, const analysis::CalibratedSeries& series,
                 const ProcessingOptions& options, ProcessingResult& result,
                 const ProgressCallback& progress);
Status runDynamic(const Session& session, const analysis::CalibratedSeries& series,
                  const ProcessingOptions& options, ProcessingResult& result,
                  const ProgressCallback& progress);

// An Error about the session's file (its path in Error::file).
Error sessionError(const Session& session, ErrorKind kind, std::string message);

// "%.*g" of a number, for messages.
std::string number(double value, int digits = 4);

}  // namespace geste::pipeline::detail
