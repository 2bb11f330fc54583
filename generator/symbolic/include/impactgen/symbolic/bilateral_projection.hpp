// @file bilateral_projection.hpp: the one place the strategies differ. Each strategy builds,
// over named intermediates, the M-orthogonal projection P = M^-1 - M^-1 C^T a^-1 C M^-1 onto
// the velocities admitted by the bilateral rows C (theory.md sections 2 and 4).
#pragma once

#include <ginac/ginac.h>

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace impactgen {

struct Definitions;

// How the generated routines evaluate the projection.
enum class Strategy {
  cofactor,     // the paper's closed form: Gram matrix a, its cofactors (error ~ cond(J)^2 u)
  qr,           // unrolled MGS on J = C M^-1/2 (error ~ cond(J) u)
  householder,  // Householder QR of J^T following the sparsity of C (error ~ cond(J) u)
};

// "cofactor", "qr" or "householder"
const char* to_string(Strategy strategy);

// A contact gradient b after projection: R = -P b and what the impact formulas need of it.
struct ProjectedGradient {
  std::vector<GiNaC::ex> R;                     // R_i = -(P b)_i, paper (1.5)
  GiNaC::ex sum_m_R2;                           // sum m_i R_i^2 = b . P b
  std::vector<GiNaC::ex> multiplier_direction;  // y = a^-1 C M^-1 b: lambda = -mu y
  std::vector<GiNaC::ex> scaled;                // qr: t = M (P b), for the Delassus entries
};

class BilateralProjection {
 public:
  virtual ~BilateralProjection() = default;
  // projects the gradient b of a contact named `name`
  virtual ProjectedGradient project(const std::string& name, const std::vector<GiNaC::ex>& b) = 0;
  // M^-1 C^T a^-1 r for a residual r of the bilateral rows (u_free = v0 - this at C v0 + c)
  virtual std::vector<GiNaC::ex> correction(const std::vector<GiNaC::ex>& residual) = 0;
  // b_j . P b_l for two projected gradients (the Delassus entry)
  virtual GiNaC::ex coupling(const std::vector<GiNaC::ex>& b_j, const ProjectedGradient& j,
                             const ProjectedGradient& l) = 0;
  // A / prod a_aa in (0, 1]: 1 for orthogonal rows, 0 for dependent ones
  virtual GiNaC::ex det_ratio() const = 0;
};

// What a projection is built from (held by reference: must outlive the projection).
struct ProjectionInputs {
  const std::vector<std::vector<GiNaC::ex>>& C;      // bilateral rows, k x n
  const std::vector<GiNaC::ex>& inv_m;               // 1 / m_i (named per point)
  const std::vector<GiNaC::ex>& masses;              // m_i
  const std::vector<std::string>& coordinate_names;  // for the intermediates' names
};

// builds the projection in `defs` with the given strategy
std::unique_ptr<BilateralProjection> make_projection(Strategy strategy, const ProjectionInputs& in,
                                                     Definitions& defs);
std::unique_ptr<BilateralProjection> make_cofactor_projection(const ProjectionInputs& in,
                                                              Definitions& defs);
std::unique_ptr<BilateralProjection> make_qr_projection(const ProjectionInputs& in,
                                                        Definitions& defs);
std::unique_ptr<BilateralProjection> make_householder_projection(const ProjectionInputs& in,
                                                                 Definitions& defs);

// true for the orthogonal strategies (qr, householder): errors ~ cond(J) u, not cond(J)^2 u
inline bool is_orthogonal(Strategy strategy) { return strategy != Strategy::cofactor; }

// sum over i < n of term(i), skipping structural zeros
template <typename Term>
GiNaC::ex sum_over(std::size_t n, Term term) {
  GiNaC::ex sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    GiNaC::ex t = term(i);
    if (!t.is_zero()) sum += t;
  }
  return sum;
}

// What the orthogonal strategies (qr, householder) share: the inner product <x, y> = x M^-1 y,
// the Delassus entries <t_j, t_l> of the scaled residuals and the stored det ratio.
class OrthogonalProjection : public BilateralProjection {
 public:
  // b_j . P b_l = <t_j, t_l>: symmetric and positive semidefinite by construction
  GiNaC::ex coupling(const std::vector<GiNaC::ex>&, const ProjectedGradient& j,
                     const ProjectedGradient& l) final {
    return inner(j.scaled, l.scaled);
  }
  GiNaC::ex det_ratio() const final { return det_ratio_; }

 protected:
  explicit OrthogonalProjection(const std::vector<GiNaC::ex>& inv_m) : inv_m_(inv_m) {}

  // <x, y> = sum x_i y_i / m_i, skipping structural zeros
  GiNaC::ex inner(const std::vector<GiNaC::ex>& x, const std::vector<GiNaC::ex>& y) const {
    return sum_over(inv_m_.size(), [&](std::size_t i) { return x[i] * y[i] * inv_m_[i]; });
  }

  const std::vector<GiNaC::ex>& inv_m_;
  GiNaC::ex det_ratio_ = 1;  // A / prod a_aa, built by the strategy
};

}  // namespace impactgen
