#pragma once
// What the workbench's worker threads (reading, processing, calibrating, exporting) say when
// the core throws: no exception may leave a worker, so each catches everything and turns it
// into a message of one shape. Call only inside a catch block.

#include <exception>
#include <new>
#include <string>

namespace geste::app {

// "not enough memory to <task>", "<failure>: <what()>" or "<failure> for an unknown reason",
// for the exception being handled.
inline std::string currentExceptionMessage(const std::string& task, const std::string& failure) {
  try {
    throw;
  } catch (const std::bad_alloc&) {
    return "not enough memory to " + task;
  } catch (const std::exception& e) {
    return failure + ": " + e.what();
  } catch (...) {
    return failure + " for an unknown reason";
  }
}

}  // namespace geste::app
