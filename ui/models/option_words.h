#pragma once
// The workbench's words for the options that core texts name (core/common/option_text.h):
// where the CLI says "--rate", the workbench names the widget that sets the option ("the
// sample rate (File > Import…)"), so a message tells a user of the window what to change
// there. One table (WorkbenchWords::name), translatable with tr(); every error or warning the
// core hands over is shown through render().

#include <QCoreApplication>
#include <QString>
#include <optional>
#include <string_view>

#include "core/common/error.h"
#include "core/common/option_text.h"

namespace geste::app {

class WorkbenchWords {
  Q_DECLARE_TR_FUNCTIONS(geste::app::WorkbenchWords)

 public:
  // "the sample rate (File > Import…)", "the site fields of the Processing panel", ...
  static QString name(Option option);
  // The option with the value it was given: "the sample rate of 100 Hz (File > Import…)".
  static QString withValue(Option option, const QString& value);
  // One placeholder: name(), or withValue() for {field=value}; a command line's syntax
  // ({rate_hz HZ}) is left out.
  static QString words(const OptionMention& mention);

  // A core text, and an error ("FILE:LINE:COLUMN: message"), in the workbench's words.
  static QString render(std::string_view core_text);
  static QString render(const Error& error);
  // The error's message alone (no file, line, column), in the workbench's words.
  static QString message(const Error& error);
  // The setting a user would change about `error`: the one that fixes it (Error::fixed_by),
  // else the first its message names; nullopt when it names none.
  static std::optional<Option> settingOf(const Error& error);
};

}  // namespace geste::app
