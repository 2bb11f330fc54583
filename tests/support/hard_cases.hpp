// @file hard_cases.hpp: the hard-case families of the accuracy study (issue 4), shared by the
// accuracy tests (tests/models/test_hard_cases.cpp) and the error sweep (bench/error_sweep.cpp).
//
// A family sweeps one parameter of one model from an easy state to a nearly singular one:
//
//   model                  family                  parameter (sweep)      what becomes singular
//   point_two_spheres      nearly_tangent_spheres  circle radius 1..1e-16 the two sphere normals
//   rigid_triangle         nearly_flat             height 1..1e-16        the three rod rows
//   double_pendulum_wall   nearly_straight         bend 1..1e-10 rad      the rod rows (m2/m1=1e16)
//   triple_pendulum_wall   nearly_straight         bends 1..1e-10 rad     the rod rows (1e-8:1:1e8)
//   double_pendulum_wall   mass_ratio              m2/m1 1e-8..1e8        nothing (right angle)
//   double_pendulum_wall   mass_ratio_dependent    m2/m1 1e-8..1e8        the rod rows (straight)
//   double_pendulum_angles nearly_straight         bend 1..1e-10 rad      M(q) (m2/m1=1e16; v2)
//   double_pendulum_angles mass_ratio              m2/m1 1e-8..1e8        nothing (right angle; v2)
//   double_pendulum_wall   grazing                 |b.v0|/(|b||v0|) ..1e-16  b.v0 (normal e_x2)
//   sphere_point_plane     grazing                 |b.v0|/(|b||v0|) ..1e-16  b.v0 (slanted normal)
//   pendulum_slanted_wall  normal_in_span          angle 1..1e-16 rad     the contact normal
//   offset_pendulum        large_offset            pivot offset 1..1e12   nothing (rounding of q)
//
// double_pendulum_angles is format v2 (generalized coordinates, dense M(q), no bilateral rows):
// the twins of double_pendulum_wall's nearly_straight and mass_ratio, with the same angles,
// masses and rates; in nearly_straight what becomes singular is M itself, its Hadamard ratio
// det M / prod M_ii = (m1 + m2 sin^2(bend)) / (m1 + m2) -> 1e-16 + bend^2. Every v0 is
// admissible there (no bilateral rows).
//
// Every case exists in double and in float. Its inputs (q, v0, the parameters it sets) are
// exactly representable in its precision and form an admissible state there: q is built from an
// exact parametrisation (angles, rigid placements), rounded, and the lengths the constraints
// need are recomputed from the rounded q, so f(q) = 0 holds to a few units of the precision's
// roundoff relative to |q|; phi(q) = 0 the same way (the contact's offset parameter is set from
// q); v0 is an exact tangent (angular rates, rigid motions, circle tangents) of the rounded q,
// rounded, so G v0 = 0 to the same relative accuracy, and b.v0 < 0 (approaching) exactly but
// possibly for the smallest grazing ratios, where rounding decides the sign.
//
// evaluate() runs every method on a case and measures it against the reference
// (impactgen::reference_impact at 50 digits, exact for these polynomial models) fed with the
// exact rational value of every input; cond(J), cond(a), the normal ratio and the Hadamard ratio
// come from the reference's exact data (eigenvalues of a = C M^-1 C^T at 80 digits), and for a
// format v2 model also cond(H), det(H) and kappa_M = |H|_F tr(H^-1), H = D^-1/2 M D^-1/2 with
// D = diag(M), from the reference's M(q) (60 digits where M is transcendental in q).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "impactgen/impact_types.hpp"

namespace impactgen_hard {

enum class Precision { float_, double_ };

// "float" or "double"
const char* to_string(Precision precision);

// unit roundoff u = epsilon / 2 of the precision
double unit_roundoff(Precision precision);

// One admissible impact state of a model.
struct HardCase {
  std::string model;   // model file stem: models/<stem>.toml or models/hard/<stem>.toml
  std::string family;  // see the table above
  double parameter = 0;
  Precision precision = Precision::double_;
  std::string contact;                                     // the contact struck
  std::vector<double> q, v0;                               // per coordinate, model-file order
  std::vector<std::pair<std::string, double>> parameters;  // set by the case; others default
};

// A family: a sweep of `parameter_name` from easy to nearly singular.
struct HardFamily {
  std::string model, family, parameter_name;
  std::vector<double> sweep;
  std::function<HardCase(double parameter, Precision precision)> make;
};

// every family of the table above
const std::vector<HardFamily>& hard_families();

// the path of a model file from its stem (models/hard/ first, then models/)
std::string model_path(const std::string& stem);

// The methods measured.
enum class Method {
  generated_cofactor,     // impactgen generate --strategy cofactor
  generated_qr,           // impactgen generate --strategy qr
  generated_householder,  // impactgen generate --strategy householder
  generated_default,      // impactgen generate (auto: cofactor for <= 1 bilateral row, else
                          // householder)
  generic_qr_dynamic,     // impactgen::generic_impact on dynamic-size Eigen objects
  generic_qr_fixed,       // impactgen::generic_impact on fixed-size Eigen objects
  dense_kkt_lu,           // impactgen::kkt_impact (equilibrated dense KKT, FullPivLU)
};
inline constexpr Method kMethods[] = {Method::generated_cofactor,    Method::generated_qr,
                                      Method::generated_householder, Method::generated_default,
                                      Method::generic_qr_dynamic,    Method::generic_qr_fixed,
                                      Method::dense_kkt_lu};

const char* to_string(Method method);

// One method on one case. The errors are NaN where there is nothing to compare: the method or
// the reference returned degenerate (or non_finite_input). A not_approaching result is compared
// as v = v0 (what the routine returns).
struct MethodRun {
  Method method = Method::generated_default;
  impactgen::ImpactStatus status = impactgen::ImpactStatus::degenerate;
  bool outputs_finite = true;        // every output finite (checked when the status is ok)
  double rel_error = 0;              // |v - v_ref|_M / |v0|_M (M = M(q) from the reference)
  double mu_rel_error = 0;           // |mu - mu_ref| / |mu_ref| (ok results of an approaching case)
  double gamma_after_error = 0;      // |gamma+ - gamma+_ref| / (|M^-1/2 b| |v0|_M)
  double gamma_after_rel_error = 0;  // |gamma+ - gamma+_ref| / |gamma+_ref|
  double conditioning = 0;           // the routine's estimate (generated, status ok; else NaN)
};

// Everything measured on one case.
struct CaseEvaluation {
  HardCase input;
  std::size_t n = 0, k = 0;      // coordinates, bilateral rows
  std::string default_strategy;  // "cofactor" or "qr": what auto chose for this model
  impactgen::ImpactStatus reference_status = impactgen::ImpactStatus::ok;
  double cond_j = 1;                // cond2(J), J = C M^-1/2 (inf when a is singular)
  double cond_a = 1;                // cond2(a) = cond(J)^2, a = C M^-1 C^T
  double normal_ratio = 1;          // |P b|_M^2 / (b^T M^-1 b) (sin^2 of b's angle to span C)
  double det_ratio = 1;             // det(a) / prod a_aa (Hadamard ratio, 1 for orthogonal rows)
  bool mass_matrix = false;         // format v2: M(q) dense (else v1: M = diag(m), H = I below)
  double cond_h = 1;                // cond2(H), H = D^-1/2 M D^-1/2, D = diag(M) (1 for v1)
  double mass_det_ratio = 1;        // det(H) = det M / prod M_ii (M's Hadamard ratio, 1 for v1)
  double mass_condition_bound = 1;  // kappa_M = |H|_F tr(H^-1) >= cond(H), the generated
                                    // routines' estimate of it (1 for v1)
  double approach_ratio = 0;        // |b.v0| / (|b| |v0|)
  double manifold_residual = 0;     // max |f_a(q)|, |phi(q)| over |grad| max(|q|, 1)
  double tangency_residual = 0;     // max |C_a v0| / (|C_a| |v0|)
  std::vector<MethodRun> runs;      // one per entry of kMethods

  const MethodRun& run(Method method) const;
};

// runs every method on the case (throws std::runtime_error for an unknown model or contact)
CaseEvaluation evaluate(const HardCase& hard_case);

}  // namespace impactgen_hard
