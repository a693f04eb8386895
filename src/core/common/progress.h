#pragma once
// Every long operation takes a ProgressCallback: it is called with the fraction done
// (0..1, non-decreasing) and returns false to ask the operation to stop, which then returns
// Error::cancelled(). An empty callback means "no progress wanted".

#include <functional>

namespace geste {

using ProgressCallback = std::function<bool(double fraction)>;

// Calls `progress` if set; true means "go on".
inline bool reportProgress(const ProgressCallback& progress, double fraction) {
  return !progress || progress(fraction);
}

// Maps the 0..1 progress of a sub-step onto [begin, end] of the caller's progress.
inline ProgressCallback subProgress(const ProgressCallback& progress, double begin, double end) {
  if (!progress) return {};
  return [progress, begin, end](double f) { return progress(begin + (end - begin) * f); };
}

}  // namespace geste
