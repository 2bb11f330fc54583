// @file hand_v2_models.hpp: format v2 models (generalized coordinates, a mass matrix M(q))
// written by hand as Model IRs, for the tests of the stages after the checker while the v2
// reader does not exist: a builder and the double pendulum of models/double_pendulum_wall.toml
// in the angles of its rods. Header-only; needs only the model IR.
#pragma once

#include <ginac/ginac.h>

#include <string>

#include "impactgen/model/model_ir.hpp"

namespace impactgen_test {

// A format v2 model written by hand: its coordinates, parameters, M(q), constraints, contacts.
class V2Model {
 public:
  // an empty v2 model named `name`
  explicit V2Model(const std::string& name) {
    model.name = name;
    model.generalized = true;
  }
  // adds a generalized coordinate; its position symbol
  GiNaC::realsymbol coordinate(const std::string& name) {
    impactgen::Coordinate c;
    c.name = name;
    c.position = GiNaC::realsymbol(name);
    c.velocity = GiNaC::realsymbol("v_" + name);
    model.coordinates.push_back(c);
    return c.position;
  }
  // adds a parameter with its default; its symbol
  GiNaC::realsymbol parameter(const std::string& name, const GiNaC::numeric& value) {
    impactgen::Parameter p;
    p.name = name;
    p.symbol = GiNaC::realsymbol(name);
    p.default_value = value;
    model.parameters.push_back(p);
    return p.symbol;
  }
  // adds a contact phi >= 0 with restitution e
  void contact(const std::string& name, const GiNaC::ex& phi, const GiNaC::ex& e = 1) {
    impactgen::ConstraintExpr c;
    c.name = name;
    c.expr = phi;
    c.restitution = e;
    model.contacts.push_back(c);
  }
  // adds a bilateral constraint f = 0
  void constraint(const std::string& name, const GiNaC::ex& f) {
    impactgen::ConstraintExpr c;
    c.name = name;
    c.expr = f;
    model.constraints.push_back(c);
  }
  impactgen::Model model;
};

// models/double_pendulum_wall.toml (m1 = 1, m2 = 3, l1 = 1, l2 = 2, d = 11/5) in th1, th2, the
// angles of the rods from the downward vertical: the bobs at l1 (sin th1, -cos th1) and that
// plus l2 (sin th2, -cos th2), so M = [[(m1 + m2) l1^2, m2 l1 l2 cos(th1 - th2)], [.., m2 l2^2]];
// the lower bob strikes the wall x = d
inline impactgen::Model double_pendulum_in_angles() {
  V2Model b("double_pendulum_angles");
  const GiNaC::realsymbol th1 = b.coordinate("th1"), th2 = b.coordinate("th2");
  const GiNaC::realsymbol m1 = b.parameter("m1", 1), m2 = b.parameter("m2", 3);
  const GiNaC::realsymbol l1 = b.parameter("l1", 1), l2 = b.parameter("l2", 2);
  const GiNaC::realsymbol d = b.parameter("d", GiNaC::numeric(11, 5));
  const GiNaC::ex c12 = m2 * l1 * l2 * GiNaC::cos(th1 - th2);
  b.model.mass_matrix = {{(m1 + m2) * l1 * l1, c12}, {c12, m2 * l2 * l2}};
  b.contact("wall", d - l1 * GiNaC::sin(th1) - l2 * GiNaC::sin(th2));
  return b.model;
}

// two coordinates q1, q2 with the constant M = [[a, b], [b, c]] and the contact q1 + q2 >= 0
inline impactgen::Model two_coordinates(const GiNaC::ex& a, const GiNaC::ex& b,
                                        const GiNaC::ex& c) {
  V2Model m("two_coordinates");
  const GiNaC::realsymbol q1 = m.coordinate("q1"), q2 = m.coordinate("q2");
  m.model.mass_matrix = {{a, b}, {b, c}};
  m.contact("floor", q1 + q2);
  return m.model;
}

}  // namespace impactgen_test
