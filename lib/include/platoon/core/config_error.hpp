#pragma once
#include <stdexcept>
#include <string>

namespace platoon {

/// The one exception type for invalid configuration or input: a bad scenario key, inconsistent
/// parameters, an unreadable file. `what()` is one line, "source: field: reason" (source and field
/// omitted when empty); apps print it and exit with code 2.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string field, std::string reason, std::string source = {})
      : std::runtime_error(format(source, field, reason)),
        field_(std::move(field)),
        reason_(std::move(reason)),
        source_(std::move(source)) {}

  const std::string& field() const { return field_; }    ///< offending key, e.g. "k_d"
  const std::string& reason() const { return reason_; }  ///< what is wrong with it
  const std::string& source() const { return source_; }  ///< file it came from, if any

 private:
  static std::string format(const std::string& source, const std::string& field, const std::string& reason) {
    std::string s;
    if (!source.empty()) s += source + ": ";
    if (!field.empty()) s += field + ": ";
    return s + reason;
  }
  std::string field_;
  std::string reason_;
  std::string source_;
};

}  // namespace platoon
