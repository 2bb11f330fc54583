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

// One coordinate: a Cartesian coordinate of a material point (format v1) or a generalized
// coordinate (format v2).
struct Coordinate {
  std::string name;
  GiNaC::realsymbol position;  // x_i (q_i)
  GiNaC::realsymbol velocity;  // v_i (symbol used by the symbolic stage)
  std::size_t point = 0;       // v1: index into Model::points; v2: unused
  SourcePos pos;
};

// A material point: each of its coordinates has mass `mass` (an expression in parameters).
struct Point {
  std::string name;
  GiNaC::ex mass;
  std::vector<std::size_t> coordinates;  // v1: indices into Model::coordinates
  std::vector<GiNaC::ex> position;       // v2: 1 to 3 expressions in the coordinates
  SourcePos pos;
};

// One elementary rotation of a spatial body: about axis 0 (x), 1 (y) or 2 (z) by `angle`.
struct AxisRotation {
  int axis = 2;
  GiNaC::ex angle;
};

// A rigid body of a format v2 model.
struct Body {
  std::string name;
  GiNaC::ex mass;
  // about the centre of mass, in body axes: 1x1 for a planar body, else 3x3 (symmetric)
  std::vector<std::vector<GiNaC::ex>> inertia;
  std::vector<GiNaC::ex> position;  // centre of mass: 2 entries (planar) or 3
  // body to world: R = R_0 R_1 ... (planar: one rotation about z by the body's angle)
  std::vector<AxisRotation> rotation;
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
  // format v2: coordinates are generalized, points are placed by `position`, bodies exist
  bool generalized = false;
  std::vector<Body> bodies;  // v2 only
  // M(q), n x n and symmetric, in the coordinates and parameters: T = 1/2 v^T M v
  // (v1: diag of the points' masses; v2: from the points' and bodies' kinematics)
  std::vector<std::vector<GiNaC::ex>> mass_matrix;

  // v1 only: mass of coordinate i as an expression in the parameters
  const GiNaC::ex& mass_of(std::size_t coordinate) const {
    return points[coordinates[coordinate].point].mass;
  }
  // true when M has no structural off-diagonal entry (every v1 model)
  bool mass_matrix_is_diagonal() const {
    for (std::size_t i = 0; i < mass_matrix.size(); ++i)
      for (std::size_t j = 0; j < mass_matrix.size(); ++j)
        if (i != j && !mass_matrix[i][j].is_zero()) return false;
    return true;
  }
};

}  // namespace impactgen
