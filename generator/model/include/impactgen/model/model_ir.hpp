// @file model_ir.hpp: the checked, immutable model every later stage reads (the "descriptor").
#pragma once

#include <ginac/ginac.h>

#include <cstdint>
#include <string>
#include <vector>

#include "impactgen/model/diagnostics.hpp"

namespace impactgen {

// A named model parameter with its exact default value.
struct Parameter {
  std::string name;
  GiNaC::realsymbol symbol;
  GiNaC::numeric default_value;
  SourcePos pos;
};

// One Cartesian coordinate of a material point; carries the point's mass.
struct Coordinate {
  std::string name;
  GiNaC::realsymbol position;  // x_i
  GiNaC::realsymbol velocity;  // v_i (symbol used by the symbolic stage)
  std::size_t point = 0;       // index into Model::points
  SourcePos pos;
};

// A material point: each of its coordinates has mass `mass` (an expression in parameters).
struct Point {
  std::string name;
  GiNaC::ex mass;
  std::vector<std::size_t> coordinates;  // indices into Model::coordinates
  SourcePos pos;
};

// A bilateral constraint f(x, t) = 0 or a contact phi(x, t) >= 0.
struct ConstraintExpr {
  std::string name;
  std::string text;  // as written in the model file
  GiNaC::ex expr;
  SourcePos pos;
  GiNaC::ex restitution = 1;  // contacts only: e in [0, 1], an expression in parameters
};

// A nonholonomic constraint: an expression linear in the velocities (dot(x)) equal to zero.
struct VelocityConstraint {
  std::string name;
  std::string text;
  GiNaC::ex expr;  // in positions, velocity symbols, parameters and t
  SourcePos pos;
};

// A set of contacts closed at the same instant, declared in [impacts].
struct ImpactSet {
  std::string name;
  std::vector<std::size_t> contacts;  // indices into Model::contacts
  SourcePos pos;
};

// A parameter folded into the code as an exact constant (generate --freeze).
struct FrozenValue {
  std::string name;
  GiNaC::numeric value;
};

struct Model {
  std::string name;  // C++ identifier: namespace of the generated code
  std::string description;
  std::string
      source_name;  // file name of the model (no directory: keeps output machine-independent)
  std::string source_text;  // raw bytes of the model file, for the banner hash
  std::vector<Parameter> parameters;
  std::vector<Point> points;
  std::vector<Coordinate> coordinates;
  std::vector<ConstraintExpr> constraints;               // bilateral
  std::vector<ConstraintExpr> contacts;                  // unilateral
  std::vector<VelocityConstraint> velocity_constraints;  // nonholonomic (bilateral)
  std::vector<ImpactSet> impacts;                        // simultaneous contact sets
  std::vector<FrozenValue> frozen;                       // folded into the code (--freeze)
  GiNaC::realsymbol time{"t"};                           // the impact instant, `t` in expressions
  bool uses_time = false;                                // some constraint or contact moves

  // mass of coordinate i as an expression in the parameters
  const GiNaC::ex& mass_of(std::size_t coordinate) const {
    return points[coordinates[coordinate].point].mass;
  }
};

}  // namespace impactgen
