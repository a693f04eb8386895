#include "ui/controllers/tone_output.h"

#include <QAudioDevice>
#include <QAudioSink>
#include <QLocale>
#include <QMediaDevices>
#include <QtEndian>
#include <vector>

namespace geste::app {

ToneOutput::ToneOutput(QObject* parent) : QObject(parent) {}

ToneOutput::~ToneOutput() {
  if (audio_) audio_->stop();
}

QByteArray ToneOutput::pcmBytes(const feedback::ToneAction& tone,
                                const feedback::PcmFormat& format) {
  const std::vector<std::int16_t> samples = feedback::synthesizeTone(tone, format);
  QByteArray bytes(static_cast<qsizetype>(samples.size() * 2), Qt::Uninitialized);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    qToLittleEndian<qint16>(samples[i], bytes.data() + 2 * i);
  }
  return bytes;
}

QAudioFormat ToneOutput::audioFormat(const feedback::PcmFormat& format) {
  QAudioFormat f;
  f.setSampleRate(static_cast<int>(format.sample_rate_hz));
  f.setChannelCount(1);
  f.setSampleFormat(QAudioFormat::Int16);
  return f;
}

QString ToneOutput::deviceName() const {
  const QAudioDevice device = QMediaDevices::defaultAudioOutput();
  return device.isNull() ? QString() : device.description();
}

QString ToneOutput::statusText() const {
  const QString name = deviceName();
  if (name.isEmpty()) {
    return tr("No audio output on this computer: tones cannot be heard here (the decisions "
              "are still listed and marked).");
  }
  QString text = tr("Audio output: %1").arg(name);
  if (sink_buffer_ms_) {
    text += tr(" · sink buffer %1 ms").arg(QLocale().toString(*sink_buffer_ms_, 'f', 1));
  }
  return text;
}

Status ToneOutput::play(const feedback::ToneAction& tone) {
  last_pcm_ = pcmBytes(tone, format_);
  last_format_ = audioFormat(format_);
  Status s = sink_ ? sink_(last_pcm_, last_format_) : playOnDevice(last_pcm_, last_format_);
  if (s) emit played();
  return s;
}

Status ToneOutput::playOnDevice(const QByteArray& pcm, const QAudioFormat& format) {
  const QAudioDevice device = QMediaDevices::defaultAudioOutput();
  if (device.isNull()) {
    return Error::processing("no audio output device: the tone cannot be played on this computer");
  }
  if (!device.isFormatSupported(format)) {
    return Error::processing("the audio output " + device.description().toStdString() +
                     " does not take 16-bit mono at " +
                     std::to_string(format.sampleRate()) + " Hz");
  }
  if (audio_) {
    audio_->stop();
    delete audio_;
  }
  buffer_.close();
  buffer_.setData(pcm);
  buffer_.open(QIODevice::ReadOnly);
  audio_ = new QAudioSink(device, format, this);
  audio_->start(&buffer_);
  if (audio_->error() != QAudio::NoError) {
    return Error::processing("the audio output " + device.description().toStdString() +
                     " could not start the tone");
  }
  const double bytes_per_s = format.sampleRate() * 2.0;
  sink_buffer_ms_ = 1000.0 * audio_->bufferSize() / bytes_per_s;
  return {};
}

}  // namespace geste::app
