#pragma once
// ToneOutput: plays a feedback rule's tone — the PCM feedback::synthesizeTone makes (16-bit
// signed mono, raised-cosine ramps) — through Qt Multimedia's QAudioSink on the default
// audio output. Without an audio device (a CI machine, a headless box) it says so in words
// the panel shows instead of failing.
//
// The buffer goes to a Sink function, QAudioSink by default; a test injects one to check the
// exact bytes and format handed over (the pitch by zero crossings), not the speaker.

#include <QAudioFormat>
#include <QBuffer>
#include <QByteArray>
#include <QObject>
#include <QPointer>
#include <QString>
#include <functional>
#include <optional>

#include "core/common/result.h"
#include "core/feedback/rules.h"
#include "core/feedback/tone.h"

class QAudioSink;

namespace geste::app {

class ToneOutput : public QObject {
  Q_OBJECT

 public:
  // Takes the PCM and its format; an Error when it cannot be played.
  using Sink = std::function<Status(const QByteArray& pcm, const QAudioFormat& format)>;

  explicit ToneOutput(QObject* parent = nullptr);
  ~ToneOutput() override;

  // The tone's samples as the sink takes them: little-endian int16, mono, at `format`'s rate.
  static QByteArray pcmBytes(const feedback::ToneAction& tone,
                             const feedback::PcmFormat& format = {});
  // The QAudioFormat of those bytes.
  static QAudioFormat audioFormat(const feedback::PcmFormat& format = {});

  // The default audio output's name, or "" when the machine has none.
  QString deviceName() const;
  bool hasDevice() const { return !deviceName().isEmpty(); }
  // One line for the panel: the device, or that there is none.
  QString statusText() const;

  // Synthesises the tone and hands it to the sink (QAudioSink unless setSink was called).
  Status play(const feedback::ToneAction& tone);
  // What the last play() handed (or, without a device, would have handed) to the sink.
  const QByteArray& lastPcm() const { return last_pcm_; }
  const QAudioFormat& lastFormat() const { return last_format_; }
  // The audio sink's buffer as Qt reports it, in time [ms]: the delay a tone waits in the
  // sink before the speaker; nullopt before a tone was played on a device.
  std::optional<double> sinkBufferMs() const { return sink_buffer_ms_; }

  void setSink(Sink sink) { sink_ = std::move(sink); }
  const feedback::PcmFormat& pcmFormat() const { return format_; }

 signals:
  void played();

 private:
  Status playOnDevice(const QByteArray& pcm, const QAudioFormat& format);

  feedback::PcmFormat format_;
  Sink sink_;
  QByteArray last_pcm_;
  QAudioFormat last_format_;
  std::optional<double> sink_buffer_ms_;
  QPointer<QAudioSink> audio_;
  QBuffer buffer_;
};

}  // namespace geste::app
