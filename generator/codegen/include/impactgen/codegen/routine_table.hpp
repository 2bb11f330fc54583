// @file routine_table.hpp: the table of the generated header's routines (name, result,
// inputs, output, per contact or not) that the dispatchers and `struct Model` are written from.
#pragma once

#include <string>
#include <string_view>

namespace impactgen {

// What a routine takes, in this order: the contact (dispatchers only), q (and t), v, v0, params.
enum RoutineInput : unsigned {
  kPositions = 1,
  kVelocities = 2,
  kInitialVelocities = 4,
  kParams = 8,
};

// Which model formats have a routine (v1: masses; v2: the mass matrix M(q)).
enum ModelFormat : unsigned {
  kFormatV1 = 1,
  kFormatV2 = 2,
  kAnyFormat = kFormatV1 | kFormatV2,
};

// One routine of the header: its declaration, and how the dispatchers and `struct Model` reach
// it. A per-contact routine is <name>_<contact>, and <name>(Contact, ...) dispatches to it.
struct RoutineSpec {
  const char* name;
  const char* result;
  unsigned inputs;     // RoutineInput flags
  const char* output;  // the output parameter ("Scalar* m"), "" for a routine returning a value
  bool per_contact;
  const char* fallback;  // per contact: the dispatcher's value for an unknown contact ("": void)
  const char* summary;   // per contact: the dispatcher's comment
  unsigned formats = kAnyFormat;  // ModelFormat flags: the model formats that have it
};

// every routine the dispatchers and `struct Model` forward, in the order `struct Model` lists
// them (the impact sets have their own types, impact_set_type)
inline constexpr RoutineSpec kRoutines[] = {
    {"masses", "void", kParams, "Scalar* m", false, "", "", kFormatV1},
    {"mass_matrix", "void", kPositions | kParams, "Scalar* M", false, "", "", kFormatV2},
    {"kinetic_energy", "Scalar", kVelocities | kParams, "", false, "", "", kFormatV1},
    {"kinetic_energy", "Scalar", kPositions | kVelocities | kParams, "", false, "", "", kFormatV2},
    {"constraint_residuals", "void", kPositions | kParams, "Scalar* f", false, "", ""},
    {"constraint_jacobian", "void", kPositions | kParams, "Scalar* G", false, "", ""},
    {"bilateral_rows", "void", kPositions | kParams, "Scalar* C", false, "", ""},
    {"bilateral_offsets", "void", kPositions | kParams, "Scalar* c", false, "", ""},
    {"state_residuals", "void", kPositions | kVelocities | kParams, "Scalar* r", false, "", ""},
    {"phi", "Scalar", kPositions | kParams, "", true, "Scalar(0)", "phi of the given contact"},
    {"contact_jacobian", "void", kPositions | kParams, "Scalar* b", true, "",
     "gradient of the given contact's phi (b[kNumCoordinates])"},
    {"contact_offset", "Scalar", kPositions | kParams, "", true, "Scalar(0)",
     "dphi/dt of the given contact"},
    {"restitution", "Scalar", kParams, "", true, "Scalar(1)", "restitution of the given contact"},
    {"normal_velocity", "Scalar", kPositions | kInitialVelocities | kParams, "", true, "Scalar(0)",
     "normal velocity of the given contact"},
    {"impact", "::impactgen::ImpactStatus", kPositions | kInitialVelocities | kParams,
     "ImpactResult<Scalar>* out", true, "::impactgen::ImpactStatus::degenerate",
     "impact on the given contact (see impact_<contact>)"},
};

// the table's entry for `name` in a model of `format` (the emitter only asks for names it lists)
const RoutineSpec& routine_spec(std::string_view name, ModelFormat format);

// the format flag of a model (generalized: v2)
inline ModelFormat model_format(bool generalized) { return generalized ? kFormatV2 : kFormatV1; }

// the name of a routine's output parameter ("m" of "Scalar* m")
std::string output_name(const RoutineSpec& r);

}  // namespace impactgen
