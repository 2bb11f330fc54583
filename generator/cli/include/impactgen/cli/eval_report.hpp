// @file eval_report.hpp: the JSON `eval` prints: the reference impact and the generic double
// path on the same data rounded to double, for one contact or several at once.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "impactgen/model/model_ir.hpp"
#include "impactgen/reference/state_file.hpp"

namespace impactgen {

// what eval computes the impact of
struct EvalInputs {
  const Model* model;
  std::vector<std::size_t> contacts;       // indices into model->contacts, each once
  std::vector<std::string> contact_names;  // their names, in the same order
  std::string impact_name;                 // the impact set asked for, or empty
  const ExactState* state;
  int digits;
};

// the impact of one contact (the reference and the generic path), into `out`
void add_single_contact_impact(const EvalInputs& in, nlohmann::ordered_json& out);

// the two-phase impact of several contacts or of an impact set, into `out`
void add_simultaneous_impact(const EvalInputs& in, nlohmann::ordered_json& out);

}  // namespace impactgen
