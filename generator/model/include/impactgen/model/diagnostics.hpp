// @file diagnostics.hpp: source positions and the error collector shared by every generator stage.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "impactgen/support/input_limits.hpp"
#include "impactgen/support/text_escape.hpp"

namespace impactgen {

// A position in a model file; line and column are 1-based, 0 means "unknown".
struct SourcePos {
  std::uint32_t line = 0;
  std::uint32_t column = 0;
};

// An error in a model file (a doubtful model is refused, not warned about, so that a build step
// never succeeds on one; the one warning is of a valid constant that only long double holds).
struct Diagnostic {
  std::string file;
  SourcePos pos;
  std::string message;
};

// Collects errors across a run so several errors can be reported before exiting.
class Diagnostics {
 public:
  explicit Diagnostics(std::string file = {}) : file_(std::move(file)) {}

  // records an error at pos in the current file, its control characters escaped (a key
  // holding a newline cannot forge a line of its own); after limits::kMaxReportedErrors errors,
  // one more says so and the rest are dropped (a file of 90,000 unknown tables)
  void error(SourcePos pos, const std::string& message) {
    ++errors_;
    if (errors_ <= limits::kMaxReportedErrors) {
      items_.push_back({file_, pos, message_safe(message)});
    } else if (errors_ == limits::kMaxReportedErrors + 1) {
      items_.push_back({file_,
                        {},
                        "more than " + std::to_string(limits::kMaxReportedErrors) +
                            " errors; the rest are not reported (kMaxReportedErrors)"});
    }
  }
  // records a warning (printed, the run goes on), once per text
  void warning(SourcePos pos, std::string message) {
    for (const Diagnostic& w : warnings_)
      if (w.message == message) return;
    warnings_.push_back({file_, pos, std::move(message)});
  }
  // the warnings as "file: warning: message" lines
  std::string warnings_text() const {
    std::string out;
    for (const Diagnostic& w : warnings_) out += format(w, "warning") + "\n";
    return out;
  }
  // true when at least one error was recorded
  bool has_errors() const { return errors_ > 0; }
  // errors recorded so far, reported or not: a check can tell whether its parts added any
  std::size_t error_count() const { return errors_; }
  const std::vector<Diagnostic>& items() const { return items_; }
  const std::string& file() const { return file_; }

  // formats one diagnostic as "file:line:col: error: message" (or `kind` for "error")
  static std::string format(const Diagnostic& d, const char* kind = "error") {
    std::string out = d.file;
    if (d.pos.line != 0) {
      out += ":" + std::to_string(d.pos.line);
      if (d.pos.column != 0) out += ":" + std::to_string(d.pos.column);
    }
    out += std::string(": ") + kind + ": " + d.message;
    return out;
  }
  // all diagnostics, one per line, in the order they were recorded
  std::string to_string() const {
    std::string out;
    for (const auto& d : items_) out += format(d) + "\n";
    return out;
  }

 private:
  std::string file_;
  std::vector<Diagnostic> items_;
  std::vector<Diagnostic> warnings_;
  std::size_t errors_ = 0;  // errors recorded, reported or not
};

}  // namespace impactgen
