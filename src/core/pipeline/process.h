#pragma once
// The pipeline's one entry point (design.md): a session and its options in, every curve out.
// The workbench calls it from a worker thread and the CLI from main: it is re-entrant (no
// globals, nothing shared between calls), reports progress and can be cancelled.
//
// Static mode:  calibration (Eq. 3 / K, b, per-sample Vcc) → [prefilter] → TRIAD or Wahba per
//               sample with its confidence → gaps interpolated → [low-pass of the angles, roll
//               and yaw unwrapped] → quaternions of the output angles.
// Dynamic mode: calibration → [prefilter] → still periods → static interval (first still
//               period ≥ 0.5 s, or [start, --static-until]) → M, H0 → θ(t), C(t) = M·R(t)ᵀ,
//               at = C·Ac − Gt → [low-pass of at] → constraint check → velocity and position
//               of the unfiltered at (ZUPT at the still periods) → force and power with a mass.

#include "core/common/result.h"
#include "core/model/session.h"
#include "core/pipeline/processing_options.h"
#include "core/pipeline/processing_result.h"

namespace geste::pipeline {

// Errors: invalid options (kUsage), a session without the channels or a calibration without
// an entry (kInput, saying what is missing), no still interval for the dynamic mode or a
// session too short for the filter (kInput / kProcessing, saying what to do), cancelled.
Result<ProcessingResult> process(const Session& session, const ProcessingOptions& options);

// The references a run uses (process()'s first step, shared with the live pipeline): --site,
// --gravity and --inclination resolved (earth::resolveEarthReferences), and Gt, Ht in NWU
// with the profile's field polarity and the north reference. Errors: the site's model, or
// references that cannot give an attitude.
struct RunReferences {
  earth::EarthReferences earth;
  attitude::AttitudeReferences attitude;
};
Result<RunReferences> resolveRunReferences(const ProcessingOptions& options);

}  // namespace geste::pipeline
