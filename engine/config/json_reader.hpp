#pragma once
// A strict typed reader over nlohmann::json: every key must be read or it is reported as unknown,
// every value is checked for type and range, every problem is recorded with its JSON pointer and
// reading goes on, so a file's errors are all reported at once. Dimensional values are converted
// from the file's unit system to SI here and nowhere else. A JSON-taking header: its users link
// nlohmann-json themselves (config_document.hpp says why).

#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/common/units.hpp"
#include "engine/config/diagnostics.hpp"

namespace storesep::config {

/// Physical dimension of a number, selecting its conversion to SI.
enum class Dimension { kNone, kLength, kMass, kForce, kDensity, kInertia, kVelocity, kAngleDeg };

/// Bounds a number must satisfy, checked in the file's units (conversions are positive scales).
struct NumberRule {
  std::optional<double> greater_than;
  std::optional<double> at_least;
  std::optional<double> less_than;
  std::optional<double> at_most;

  static NumberRule Any() { return {}; }
  static NumberRule Positive() { return {0.0, std::nullopt, std::nullopt, std::nullopt}; }
  static NumberRule NonNegative() { return {std::nullopt, 0.0, std::nullopt, std::nullopt}; }
  static NumberRule Closed(double lo, double hi) { return {std::nullopt, lo, std::nullopt, hi}; }
  static NumberRule HalfOpen(double lo, double hi_exclusive) { return {std::nullopt, lo, hi_exclusive, std::nullopt}; }
};

/// Escapes a key for use in a JSON pointer (RFC 6901: "~" -> "~0", "/" -> "~1").
std::string EscapePointerToken(std::string_view key);

class ArrayReader;

/// Reads one JSON object. Keys not read by the time Finish() runs (or the reader is destroyed)
/// are reported as unknown, with a suggestion when a known key is a near miss.
class ObjectReader {
 public:
  /// `node` may be any JSON value; a non-object is reported once and reads then return defaults.
  ObjectReader(const nlohmann::json& node, std::string pointer, units::ToSI to_si, Diagnostics& diagnostics);
  ObjectReader(const ObjectReader&) = delete;
  ObjectReader& operator=(const ObjectReader&) = delete;
  ObjectReader(ObjectReader&& other) noexcept;
  ~ObjectReader();

  bool IsObject() const { return node_ != nullptr; }
  bool Has(std::string_view key) const;
  const std::string& Pointer() const { return pointer_; }
  std::string PointerTo(std::string_view key) const { return pointer_ + "/" + EscapePointerToken(key); }

  /// Numbers; the result is in SI. Missing required keys are reported and give 0.
  double Number(std::string_view key, NumberRule rule = {}, Dimension dimension = Dimension::kNone);
  double NumberOr(std::string_view key, double fallback_si, NumberRule rule = {}, Dimension dimension = Dimension::kNone);
  std::optional<double> OptionalNumber(std::string_view key, NumberRule rule = {}, Dimension dimension = Dimension::kNone);
  int Integer(std::string_view key, int minimum, int maximum);
  int IntegerOr(std::string_view key, int fallback, int minimum, int maximum);
  bool BoolOr(std::string_view key, bool fallback);
  std::string String(std::string_view key);
  std::string StringOr(std::string_view key, std::string fallback);
  std::optional<std::string> OptionalString(std::string_view key);

  /// A string from a fixed set of names, returned as the matching enumerator.
  template <class Enum>
  Enum Choice(std::string_view key, std::initializer_list<std::pair<std::string_view, Enum>> choices);
  template <class Enum>
  Enum ChoiceOr(std::string_view key, Enum fallback, std::initializer_list<std::pair<std::string_view, Enum>> choices);

  /// A list of numbers (each checked against rule, converted to SI).
  std::vector<double> NumberList(std::string_view key, NumberRule rule = {}, Dimension dimension = Dimension::kNone,
                                 std::size_t min_items = 0);

  /// Nested object, reported missing if required and absent. An absent optional object gives nullopt.
  ObjectReader Object(std::string_view key);
  std::optional<ObjectReader> OptionalObject(std::string_view key);
  ArrayReader Array(std::string_view key, std::size_t min_items = 0, std::size_t max_items = SIZE_MAX);
  std::optional<ArrayReader> OptionalArray(std::string_view key, std::size_t min_items = 0,
                                           std::size_t max_items = SIZE_MAX);
  /// The keys of this object, marked as read, for maps keyed by user-chosen names.
  std::vector<std::string> TakeAllKeys();
  /// The raw value of a key, marked as read (nullptr if absent), for values with several forms.
  const nlohmann::json* Raw(std::string_view key);

  /// Reports keys never read. Called by the destructor if not called before.
  void Finish();

  units::ToSI ToSI() const { return to_si_; }
  Diagnostics& Errors() const { return *diagnostics_; }
  /// Records a rule broken by the value at `key`.
  void Fail(std::string_view key, std::string rule) const;
  void FailHere(std::string rule) const;

 private:
  const nlohmann::json* Lookup(std::string_view key, bool required);
  std::optional<double> ReadNumber(std::string_view key, bool required, NumberRule rule, Dimension dimension);
  std::optional<double> CheckedNumber(const nlohmann::json& value, const std::string& pointer, NumberRule rule,
                                      Dimension dimension) const;
  std::optional<std::string> ReadString(std::string_view key, bool required);
  std::optional<std::size_t> ReadChoice(std::string_view key, bool required, const std::vector<std::string_view>& names);

  const nlohmann::json* node_;
  std::string pointer_;
  units::ToSI to_si_;
  Diagnostics* diagnostics_;
  std::set<std::string, std::less<>> read_keys_;
  bool finished_ = false;
};

/// Reads one JSON array element by element.
class ArrayReader {
 public:
  ArrayReader(const nlohmann::json* node, std::string pointer, units::ToSI to_si, Diagnostics& diagnostics)
      : node_(node), pointer_(std::move(pointer)), to_si_(to_si), diagnostics_(&diagnostics) {}
  std::size_t Size() const { return node_ ? node_->size() : 0; }
  ObjectReader ObjectAt(std::size_t index) const;
  std::string PointerAt(std::size_t index) const { return pointer_ + "/" + std::to_string(index); }
  const std::string& Pointer() const { return pointer_; }

 private:
  const nlohmann::json* node_;
  std::string pointer_;
  units::ToSI to_si_;
  Diagnostics* diagnostics_;
};

/// Converts a value in the file's unit system to SI.
double ConvertToSI(double value, Dimension dimension, const units::ToSI& to_si);

template <class Enum>
Enum ObjectReader::Choice(std::string_view key, std::initializer_list<std::pair<std::string_view, Enum>> choices) {
  std::vector<std::string_view> names;
  for (const auto& choice : choices) names.push_back(choice.first);
  const auto index = ReadChoice(key, true, names);
  return index ? (choices.begin() + *index)->second : choices.begin()->second;
}

template <class Enum>
Enum ObjectReader::ChoiceOr(std::string_view key, Enum fallback,
                            std::initializer_list<std::pair<std::string_view, Enum>> choices) {
  std::vector<std::string_view> names;
  for (const auto& choice : choices) names.push_back(choice.first);
  const auto index = ReadChoice(key, false, names);
  return index ? (choices.begin() + *index)->second : fallback;
}

}  // namespace storesep::config
