#pragma once
// Errors found while reading a config or study file, each tied to a JSON pointer.

#include <string>
#include <vector>

namespace storesep::config {

/// One broken rule: `pointer` is an RFC 6901 JSON pointer ("" is the document root), `value` the
/// offending value as JSON text (empty when the rule is about a missing or absent value).
struct Diagnostic {
  std::string pointer;
  std::string value;
  std::string rule;
};

/// Formats as `FILE: POINTER = VALUE: RULE` (or `FILE: POINTER: RULE` without a value), the form
/// every storesep tool prints, e.g. `configs/x.json: /stores/1/mass = -3: must be > 0`.
std::string FormatDiagnostic(const std::string& file, const Diagnostic& diagnostic);

/// Collects every problem in a file instead of stopping at the first.
class Diagnostics {
 public:
  void Add(std::string pointer, std::string value, std::string rule) {
    items_.push_back({std::move(pointer), std::move(value), std::move(rule)});
  }
  bool Empty() const { return items_.empty(); }
  std::size_t Count() const { return items_.size(); }
  const std::vector<Diagnostic>& Items() const { return items_; }
  std::vector<std::string> Format(const std::string& file) const;

 private:
  std::vector<Diagnostic> items_;
};

}  // namespace storesep::config
