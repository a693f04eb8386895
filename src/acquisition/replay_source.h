#pragma once
// Any recorded session streamed again through the live path, at 1x, Nx or as fast as possible
// (speed 0), so the recorder, the live pipeline and the workbench's live panel can be tested
// and shown without a device. The file is read at open() by io::readSession (every format
// the readers know); sample n of the stream is row n, so a replay recorded again gives the
// file's values back (to its printed precision) on a time base that starts at 0.

#include <optional>
#include <string>
#include <vector>

#include "acquisition/pacer.h"
#include "acquisition/source.h"
#include "core/io/session_reader.h"
#include "core/model/session.h"

namespace geste::acq {

struct ReplaySourceOptions {
  std::string path;
  io::ReadOptions read;  // --rate for a file without a time column, --columns
  double speed = 1.0;    // times real time; 0 = as fast as possible [-]
  bool isValid(std::string* why) const;
};

class ReplaySource final : public Source {
 public:
  explicit ReplaySource(ReplaySourceOptions options);

  std::string kind() const override { return "replay"; }
  DeviceInfo device() const override;
  // The file's channels (physical = the channel's name) at its own rate.
  AcquisitionConfig defaultConfig() const override;
  // As fast as possible (speed 0) nothing is due at any time, so nothing is lost by waiting.
  bool losesNothingWhenLate() const override { return options_.speed == 0.0; }
  Status open() override;
  Result<AppliedConfig> configure(const AcquisitionConfig& config) override;
  Status start() override;
  ReadStatus read(Block& block, Event& event, std::chrono::milliseconds timeout) override;
  Status stop() override;
  void close() override;

  // The session as read (empty before open()).
  const Session& session() const { return session_; }

 private:
  ReplaySourceOptions options_;
  Session session_;
  bool opened_ = false;
  double rate_hz_ = 0.0;
  std::vector<const std::vector<double>*> columns_;  // per scan position
  std::size_t block_scans_ = 1;
  Pacer pacer_;
  bool running_ = false;
  std::uint64_t next_index_ = 0;
  std::optional<Event> final_;
};

}  // namespace geste::acq
