// @file state_file.hpp: STATE.json -> exact rational state (positions, velocities, parameters).
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <vector>

#include "impactgen/model/model_ir.hpp"

namespace impactgen {

// An exact state of a model, every value a rational, per coordinate: the points' Cartesian
// coordinates (format v1) or the generalized coordinates (format v2).
struct ExactState {
  std::vector<GiNaC::numeric> positions;   // per coordinate
  std::vector<GiNaC::numeric> velocities;  // per coordinate
  std::vector<GiNaC::numeric> parameters;  // per parameter (defaults where omitted)
  GiNaC::numeric time = 0;                 // the impact instant t (moving constraints)
};

// "3/5", "-0.125", "1e-3", "2.5E+2" -> exact rational; nullopt if malformed or beyond the limits
// of the decimal literal reader (decimal_literal.hpp), `error` then says which (empty when
// malformed). Time linear in the text.
std::optional<GiNaC::numeric> parse_exact_number(const std::string& text, std::string& error);
// the same without the reason
std::optional<GiNaC::numeric> parse_exact_number(const std::string& text);

// the exact rational value of a finite double (0.1 -> 3602879701896397/36028797018963968),
// subnormals included
GiNaC::numeric exact_value_of(double value);

// reads STATE.json text: {"positions": {...}, "velocities": {...}, "parameters": {...},
// "t": ...} (t optional, default 0), positions and velocities keyed by coordinate name;
// JSON numbers are doubles converted exactly, strings are exact decimals or fractions; refuses
// (nullopt, `error` set) duplicate keys at any depth, the limits of input_limits.hpp, and
// parameters outside their domain (a point's or body's mass not positive, a restitution outside
// [0, 1]); `error_pos`, when given, receives the LINE:COL the error points at (the key or
// value at fault, else the top-level value); `error` has its control characters escaped
std::optional<ExactState> read_state(const std::string& json_text, const Model& model,
                                     std::string& error, SourcePos* error_pos = nullptr);

}  // namespace impactgen
